// Messages joined from parts (a reason from the system, then what to do)
// read as sentences: each part ends with a full stop before the next begins.
#ifndef RONNY_WIDGETS_SENTENCE_HPP
#define RONNY_WIDGETS_SENTENCE_HPP

#include <QString>

namespace ronny::widgets {

// `text` trimmed, with a full stop added unless it ends a sentence already
// (".", "!", "?", "…"); empty stays empty.
QString asSentence(const QString &text);

} // namespace ronny::widgets

#endif
