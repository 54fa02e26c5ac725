# ronny::report_page: the mission report as one page (PNG, PDF) drawn with
# Qt's own QPainter, QPdfWriter and QImage (Qt6::Gui, no widgets), so that
# `ronny report --png/--pdf` (app/cli) and the station (app/widgets) draw
# the same page from the same mission::Report; and the mission's colours,
# which the window's event list uses too. See docs/mission.md.
ronny_app_library(report_page
    mission_colours.hpp mission_colours.cpp
    driven_path.hpp driven_path.cpp
    recording_report.hpp recording_report.cpp
    page_layout.hpp page_layout.cpp
    page_column.hpp page_column.cpp
    page_texts.hpp page_texts.cpp
    report_painter.hpp report_painter.cpp
    report_files.hpp report_files.cpp)
target_link_libraries(ronny_report_page PUBLIC ronny::mission ronny::pose Qt6::Gui)
