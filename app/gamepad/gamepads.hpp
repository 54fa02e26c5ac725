// The gamepads connected now, plugged and unplugged while the station runs,
// and the reading of the one chosen to drive. Built on SDL2's
// game-controller API where SDL2 was found at build time
// (gamepads_sdl.cpp); without it (gamepads_without_sdl.cpp) the list stays
// empty and unavailableReason() says why.
//
// The first gamepad plugged in is chosen; when the chosen one is
// unplugged, the next one connected is, starting with nothing held.
#ifndef RONNY_GAMEPAD_GAMEPADS_HPP
#define RONNY_GAMEPAD_GAMEPADS_HPP

#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>

#include "gamepad/gamepad_reading.hpp"

namespace ronny::gamepad {

struct GamepadInfo {
    int id;       // SDL's instance id: unique while the station runs
    QString name; // as SDL knows the controller
};

class Gamepads : public QObject {
    Q_OBJECT
public:
    // How often the controllers are read: a dead-man let go is seen within
    // this.
    static constexpr int kPollIntervalMs = 10;

    explicit Gamepads(QObject *parent = nullptr);
    ~Gamepads() override;

    // Empty when gamepads can be used.
    QString unavailableReason() const { return unavailableReason_; }
    QList<GamepadInfo> connected() const { return connected_; }
    std::optional<int> chosen() const { return chosen_; }
    void choose(int id);
    GamepadReading reading() const { return reading_; }

    // Reads the controllers now (the timer does it every kPollIntervalMs).
    void poll();

signals:
    void connectedChanged();
    void chosenChanged(std::optional<int> id);
    void readingChanged(const ronny::gamepad::GamepadReading &reading);
    // The chosen gamepad went away (unplugged, its battery empty).
    void chosenUnplugged();

private:
    struct Backend;
    void setReading(const GamepadReading &reading);
    void setChosen(std::optional<int> id);

    std::unique_ptr<Backend> backend_;
    QTimer pollTimer_;
    QString unavailableReason_;
    QList<GamepadInfo> connected_;
    std::optional<int> chosen_;
    GamepadReading reading_;
};

} // namespace ronny::gamepad

#endif
