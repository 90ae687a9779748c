# CLI contract tests: exit codes, JSON fields, line-numbered input errors (DESIGN.md).
set(CLI_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set(DATA ${PROJECT_SOURCE_DIR}/data)
set(FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

function(arcid_cli_test name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR;STDIN" "ARGS" ${ARGN})
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:arcid> "-DARGS=${C_ARGS}" -DEXPECT_EXIT=${C_EXIT}
    "-DEXPECT_STDOUT=${C_STDOUT}" "-DEXPECT_STDERR=${C_STDERR}" "-DSTDIN=${C_STDIN}"
    -P ${CLI_CHECK})
endfunction()

arcid_cli_test(list ARGS list EXIT 0 STDOUT "hyper.*algebraic")
arcid_cli_test(list_json ARGS list --json EXIT 0 STDOUT "\"circle2\"")
arcid_cli_test(fit2d_exact_json
  ARGS fit2d --method hyper --input ${FIXTURES}/exact_circle.csv --json
  EXIT 0 STDOUT "\"status\": \"ok\".*\"radius\": (2\\.0|1\\.99999999999)")
arcid_cli_test(fit2d_stdin ARGS fit2d --method kasa --json STDIN ${FIXTURES}/exact_circle.csv
  EXIT 0 STDOUT "\"center\": \\[[^]]*1\\.0")
arcid_cli_test(fit2d_collinear_status
  ARGS fit2d --method hyper --input ${FIXTURES}/collinear.csv --json
  EXIT 1 STDOUT "\"status\": \"degenerate_input\"")
arcid_cli_test(fit2d_too_few ARGS fit2d --method hyper --input ${FIXTURES}/two_points.csv
  EXIT 1 STDOUT "too_few_points")
arcid_cli_test(fit2d_malformed_line
  ARGS fit2d --method hyper --input ${FIXTURES}/malformed.csv
  EXIT 2 STDERR "malformed\\.csv:4:")
arcid_cli_test(fit2d_missing_file ARGS fit2d --method hyper --input /nonexistent.csv
  EXIT 2 STDERR "cannot open")
arcid_cli_test(fit2d_unknown_method ARGS fit2d --method nope --input ${FIXTURES}/exact_circle.csv
  EXIT 2 STDERR "unknown 2D method")
arcid_cli_test(bad_usage ARGS fit2d EXIT 2 STDERR "method")
arcid_cli_test(demo_data ARGS fit2d --method hyper --input ${DATA}/arc60_sigma006.csv
  EXIT 0 STDOUT "status +ok")
arcid_cli_test(ankle_workspace_json ARGS ankle workspace --json EXIT 0
  STDOUT "\"table1\": {[^}]*\"x\": \\[[^]]*-32\\.5[^}]*}.*\"table2\": {[^}]*\"roll\".*\"table3\": {.*\"axis_angles\": {[^}]*\"knee_uaj\": 38\\.22[^}]*\"uaj_stj\": 60\\.21.*\"seed\": {.*\"table3\": {[^}]*-67\\.6")
arcid_cli_test(ankle_workspace_text ARGS ankle workspace EXIT 0
  STDOUT "roll +-20\\.711 \\(-20\\.710\\).*Table 3 is NOT")
arcid_cli_test(ankle_needs_subcommand ARGS ankle EXIT 2 STDERR "subcommand")
arcid_cli_test(ankle_bad_uncertainty ARGS ankle workspace --uncertainty-sd -1 EXIT 2
  STDERR "uncertainty-sd")
