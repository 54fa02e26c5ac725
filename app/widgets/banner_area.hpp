// A strip above the map for notices that must not be missed (a lost link,
// stale values, a recording that failed): it takes no space while it holds
// no visible banner and grows by each banner shown in it.
#ifndef RONNY_WIDGETS_BANNER_AREA_HPP
#define RONNY_WIDGETS_BANNER_AREA_HPP

#include <QVBoxLayout>
#include <QWidget>

namespace ronny::widgets {

class BannerArea : public QWidget {
    Q_OBJECT
public:
    explicit BannerArea(QWidget *parent = nullptr);

    // Takes `banner` (it becomes a child of the area) and shows it below the
    // banners already there. Hide or delete the banner to remove it.
    void addBanner(QWidget *banner);
    int visibleBannerCount() const;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void updateVisibility();

    QVBoxLayout *layout_;
};

} // namespace ronny::widgets

#endif
