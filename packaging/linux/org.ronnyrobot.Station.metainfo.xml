<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.ronnyrobot.Station</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Ronny Ground Station</name>
  <summary>Map, sensors, teleoperation and tuning for the Ronny rescue robot</summary>
  <description>
    <p>
      The ground station of Ronny, a rescue robot that explores an unknown maze, finds the
      people in distress and delivers supplies to them by the shortest path. It talks to the
      robot over its Bluetooth serial port, or to a built-in simulated robot when none is
      attached.
    </p>
    <ul>
      <li>The robot's map as it explores, with walls, the goal and the path driven</li>
      <li>The five distance sensors, odometry, tape sensor and mode</li>
      <li>Keyboard teleoperation in manual mode, and regulator tuning</li>
      <li>A simulated robot in a simulated maze, running the robot's own firmware</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.ronnyrobot.Station.desktop</launchable>
  <provides>
    <binary>ronny-station</binary>
    <binary>ronny</binary>
  </provides>
  <categories>
    <category>Development</category>
    <category>Electronics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-13"/>
  </releases>
</component>
