// The text the protocol log shows in a cell.
#ifndef RONNY_TESTS_SUPPORT_LOG_CELLS_HPP
#define RONNY_TESTS_SUPPORT_LOG_CELLS_HPP

#include <QString>

#include "model/protocol_log.hpp"

namespace ronny::test {

inline QString cell(const model::ProtocolLog &log, int row, int column)
{
    return log.data(log.index(row, column), Qt::DisplayRole).toString();
}

} // namespace ronny::test

#endif
