// Reading files without holding up the window: `read` runs on a thread of
// its own (low priority) and `use` gets its result on the GUI thread, unless
// `owner` is gone by then.
#ifndef RONNY_WIDGETS_OFF_THREAD_HPP
#define RONNY_WIDGETS_OFF_THREAD_HPP

#include <QObject>
#include <QThread>
#include <memory>
#include <utility>

namespace ronny::widgets {

template <typename Result, typename Read, typename Use>
void readOffThread(QObject *owner, Read read, Use use)
{
    auto result = std::make_shared<Result>();
    QThread *reader = QThread::create([result, read] { *result = read(); });
    QObject::connect(reader, &QThread::finished, owner, [result, use] { use(std::move(*result)); });
    QObject::connect(reader, &QThread::finished, reader, &QObject::deleteLater);
    reader->start(QThread::LowPriority);
}

} // namespace ronny::widgets

#endif
