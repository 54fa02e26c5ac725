# ronny::link: every source of robot bytes behind one face (Link): serial
# ports, the in-process simulated robot, replays of session recordings; their
# threads, decoding, the recording of a link's bytes into the session folder,
# port watching. It knows nothing of the models (the Session, app/session,
# joins a link to them). QtCore and QtSerialPort: no widgets.
set(CMAKE_AUTOMOC ON)
ronny_app_library(link
    monotonic_clock.hpp
    link_state.hpp link_state.cpp
    decoded_batch.hpp decoded_batch.cpp
    link.hpp link.cpp
    link_worker.hpp link_worker.cpp
    pending_events.hpp pending_events.cpp
    session_folder.hpp session_folder.cpp
    threaded_link.hpp threaded_link.cpp
    reconnect_backoff.hpp reconnect_backoff.cpp
    serial_error_advice.hpp serial_error_advice.cpp
    serial_worker.hpp serial_worker.cpp
    port_path.hpp port_path.cpp
    serial_link.hpp serial_link.cpp
    sim_worker.hpp sim_worker.cpp
    sim_link.hpp sim_link.cpp
    replay_cursor.hpp replay_cursor.cpp
    replay_marks.hpp replay_marks.cpp
    replay_timeline.hpp replay_timeline.cpp
    replay_scan.hpp replay_scan.cpp
    replay_link.hpp replay_link.cpp
    session_recorder.hpp session_recorder.cpp
    port_watcher.hpp port_watcher.cpp)
target_link_libraries(ronny_link PUBLIC ronny::protocol_cpp ronny::recording ronny::mission ronny::sim
                                        Qt6::Core Qt6::SerialPort)
