#include "link/link.hpp"

namespace ronny::link {

Link::Link(QObject *parent) : QObject(parent)
{
    registerLinkMetaTypes();
    statusText_ = tr("Not connected.");
}

void Link::setState(LinkState state, const QString &text)
{
    state_ = state;
    statusText_ = text;
    emit stateChanged(state, text);
}

} // namespace ronny::link
