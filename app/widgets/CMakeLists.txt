# ronny::widgets: the station's panels, one widget per file. They show the
# models (ronny::model) and the links (ronny::link), and turn user intent
# into frames the session sends (ronny::session); the colours live here.
set(CMAKE_AUTOMOC ON)
ronny_app_library(widgets
    paint_throttle.hpp paint_throttle.cpp
    elided_label.hpp elided_label.cpp
    summary_label.hpp summary_label.cpp
    sentence.hpp sentence.cpp
    focus_ring.hpp focus_ring.cpp
    dialect_notice.hpp dialect_notice.cpp
    map_view.hpp map_view.cpp
    map_path_layer.hpp map_path_layer.cpp
    heading_text.hpp heading_text.cpp
    map_panel.hpp map_panel.cpp
    robot_drawing.hpp robot_drawing.cpp
    sensor_panel.hpp sensor_panel.cpp
    panel_scroll_area.hpp panel_scroll_area.cpp
    teleop_controller.hpp teleop_controller.cpp
    teleop_pad.hpp teleop_pad.cpp
    tuning_input.hpp tuning_input.cpp
    tuning_field.hpp tuning_field.cpp
    tuning_panel.hpp tuning_panel.cpp
    connection_bar.hpp connection_bar.cpp
    link_status_bar.hpp link_status_bar.cpp
    link_banner.hpp link_banner.cpp
    sim_controls.hpp sim_controls.cpp
    clock_text.hpp clock_text.cpp
    mission_texts.hpp mission_texts.cpp
    mission_strip.hpp mission_strip.cpp
    mission_report.hpp mission_report.cpp
    mission_report_window.hpp mission_report_window.cpp
    event_timeline_view.hpp event_timeline_view.cpp
    replay_seek_bar.hpp replay_seek_bar.cpp
    replay_controls.hpp replay_controls.cpp
    palette_colours.hpp palette_colours.cpp
    axis_ticks.hpp axis_ticks.cpp
    label_cache.hpp label_cache.cpp
    sensor_plot.hpp sensor_plot.cpp
    sensor_plot_panel.hpp sensor_plot_panel.cpp
    session_list.hpp session_list.cpp
    recording_notice.hpp recording_notice.cpp
    error_row_colours.hpp error_row_colours.cpp
    inspector_filter.hpp inspector_filter.cpp
    protocol_inspector.hpp protocol_inspector.cpp
    about_dialog.hpp about_dialog.cpp
    keyboard_help_dialog.hpp keyboard_help_dialog.cpp
    banner_area.hpp banner_area.cpp
    message_banner.hpp message_banner.cpp
    dock_on_screen.hpp dock_on_screen.cpp
    reading_order.hpp reading_order.cpp
    off_thread.hpp
    session_note.hpp session_note.cpp
    session_info.hpp session_info.cpp
    session_result.hpp session_result.cpp
    session_table_model.hpp session_table_model.cpp
    session_trash.hpp session_trash.cpp
    fitted_columns.hpp fitted_columns.cpp
    note_delegate.hpp note_delegate.cpp
    gain_set.hpp gain_set.cpp
    gain_set_bar.hpp gain_set_bar.cpp
    test_run_view.hpp test_run_view.cpp
    run_overlay_plot.hpp run_overlay_plot.cpp
    run_overlay.hpp run_overlay.cpp)
target_link_libraries(ronny_widgets PUBLIC ronny::session ronny::teleop ronny::link ronny::model ronny::mission ronny::runscore ronny::report_page
                                    Qt6::Gui Qt6::Widgets
                                    PRIVATE ronny::version)
