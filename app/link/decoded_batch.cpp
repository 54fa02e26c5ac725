#include "link/decoded_batch.hpp"

#include "link/link_state.hpp"

namespace ronny::link {

void registerLinkMetaTypes()
{
    qRegisterMetaType<DecodedBatch>();
    qRegisterMetaType<LinkState>();
}

} // namespace ronny::link
