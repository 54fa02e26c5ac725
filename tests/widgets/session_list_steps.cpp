#include "tests/widgets/session_list_steps.hpp"

#include <QSignalSpy>
#include <QTest>

#include "tests/support/event_loop.hpp"

namespace ronny::test {

bool refreshOf(widgets::SessionList &list, const std::function<void()> &change)
{
    QSignalSpy refreshed(&list, &widgets::SessionList::refreshed);
    change();
    return waitUntil([&] { return !refreshed.isEmpty(); });
}

void clickRow(widgets::SessionList &list, int row)
{
    QTableView *table = list.table();
    const QRect cell = table->visualRect(list.model()->index(row, widgets::SessionTableModel::Started));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
}

} // namespace ronny::test
