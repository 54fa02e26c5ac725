# ronny::session: the station's session with the robot. The Session owns the
# current link (app/link), its recording and the models (app/model), and is
# the one path between them, live or replayed; the command frames are what
# the station sends through it. QtCore only: no widgets.
set(CMAKE_AUTOMOC ON)
ronny_app_library(session
    command_frames.hpp command_frames.cpp
    session.hpp session.cpp)
target_link_libraries(ronny_session PUBLIC ronny::link ronny::model ronny::protocol Qt6::Core
                                    PRIVATE ronny::version)
