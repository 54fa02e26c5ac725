# ronny::link: every source of robot bytes behind one face (Link): serial
# ports, the in-process simulated robot, replays of session recordings; their
# threads, decoding, the recording of a link's bytes into the session folder,
# port watching. It knows nothing of the models (the Session, app/session,
# joins a link to them). QtCore and QtSerialPort: no widgets.
set(CMAKE_AUTOMOC ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
ronny_app_library(link ${RONNY_LINK_SOURCES})
target_link_libraries(ronny_link PUBLIC ronny::protocol_cpp ronny::recording ronny::mission ronny::sim
                                        Qt6::Core Qt6::SerialPort)
