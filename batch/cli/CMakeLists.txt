# The privmap executable: one file per subcommand, progress bars, JSON printing. privmap_cli
# holds everything but main() so the tests can call the commands; neither is installed as a
# library.
privmap_add_library(cli PRIVATE_TARGET
  src/interrupt.cpp
  src/option_checks.cpp
  src/progress_bar.cpp
  src/json_output.cpp
  src/config_csv.cpp
  src/group_rows.cpp
  src/inspect.cpp
  src/inspect_visibility.cpp
  src/roadmap_command.cpp
  src/export_command.cpp
  src/view_inputs.cpp
  src/view_command.cpp
  src/label_command.cpp
  src/stage_file_inputs.cpp
  src/sweep_command.cpp
  src/front_command.cpp
  src/sweep_from_front.cpp
  src/audit_command.cpp
  src/allowed_collisions_io.cpp
  src/inspect_command.cpp
  src/run_command.cpp
  src/plan_command.cpp
  src/stage_command.cpp
  src/bench_command.cpp
)
target_link_libraries(privmap_cli PUBLIC privmap::experiment privmap::workflow privmap::audit privmap::bench
                                  PRIVATE CLI11::CLI11)

add_executable(privmap src/main.cpp)
target_link_libraries(privmap PRIVATE privmap_cli CLI11::CLI11 privmap_warnings)
# build/privmap, where the README's commands expect it.
set_target_properties(privmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
