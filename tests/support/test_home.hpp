// HOME and XDG_DATA_HOME in a temporary folder for as long as the object
// lives (the old values come back after it): the desktop's trash, the data
// folders and the session folders of a test are real folders under it, on
// the same file system, and never the user's.
#ifndef RONNY_TESTS_SUPPORT_TEST_HOME_HPP
#define RONNY_TESTS_SUPPORT_TEST_HOME_HPP

#include <QByteArray>
#include <QString>
#include <QTemporaryDir>

namespace ronny::test {

class TestHome {
public:
    TestHome();
    ~TestHome();
    TestHome(const TestHome &) = delete;
    TestHome &operator=(const TestHome &) = delete;

    QString path() const { return dir_.path(); }
    // A folder under the home, made now.
    QString folder(const QString &relative) const;
    // The home trash as the desktop (and Qt) find it: DATA/Trash, with
    // files/ and info/ inside.
    QString trash() const;
    // A file where the trash would be made: this home has no trash.
    void blockTheTrash() const;

private:
    QTemporaryDir dir_;
    QByteArray oldHome_;
    QByteArray oldDataHome_;
    bool hadDataHome_ = false;
};

} // namespace ronny::test

#endif
