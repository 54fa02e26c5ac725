// The 17x17 view window over the 33x33 map and the rules by which it slides.
//
// The maze fits in 15x15 squares plus its walls, so 17x17 squares can show all
// of it, but where it lies in the 33x33 matrix is unknown until the robot has
// explored it. The window therefore starts centred on the start square and
// moves, by as little as possible, whenever received data would fall outside.
#ifndef RONNY_MODEL_MAP_WINDOW_HPP
#define RONNY_MODEL_MAP_WINDOW_HPP

#include <QPoint>
#include <QRect>

namespace ronny::model {

// Map coordinates: x is the row (north decreases x), y is the column (east
// increases y), both 0..32. In QPoint/QRect we store x in x() and y in y().
class MapWindow {
public:
    static constexpr int kMapSize = 33;
    static constexpr int kWindowSize = 17;
    static constexpr int kMaxOrigin = kMapSize - kWindowSize; // 16
    static constexpr int kStartCoordinate = 16;

    MapWindow();

    // Top-left map cell shown (row, column).
    QPoint origin() const { return origin_; }
    bool contains(QPoint cell) const;

    // The bounding box of all data received so far (empty when none).
    QRect dataBounds() const { return bounds_; }

    // Takes note of data at `cell` and slides the window:
    // - if the bounds of all data fit in 17x17, the window moves the least
    //   distance that shows all of them;
    // - if they do not (data spread wider than any maze can be), the newest
    //   cell is kept visible with the least movement.
    // Returns true when the origin changed.
    bool include(QPoint cell);

    // Back to the start: no data, centred on the start square.
    void reset();

private:
    static int slideAxis(int origin, int low, int high);

    QPoint origin_;
    QRect bounds_;
};

} // namespace ronny::model

#endif
