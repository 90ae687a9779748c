# CLI contract tests: exit codes, JSON fields, line-numbered input errors (docs/conventions.md §4).
set(CLI_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set(DATA ${PROJECT_SOURCE_DIR}/data)
set(FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

function(arcid_cli_test name)
  cmake_parse_arguments(C "TTY;SHELL" "EXIT;STDOUT;STDERR;STDIN;REJECT;NO_GLOB" "ARGS" ${ARGN})
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:arcid> "-DARGS=${C_ARGS}" -DEXPECT_EXIT=${C_EXIT}
    "-DEXPECT_STDOUT=${C_STDOUT}" "-DEXPECT_STDERR=${C_STDERR}" "-DSTDIN=${C_STDIN}"
    "-DREJECT=${C_REJECT}" "-DNO_GLOB=${C_NO_GLOB}" -DTTY=${C_TTY} -DSHELL=${C_SHELL}
    -P ${CLI_CHECK})
endfunction()

arcid_cli_test(list ARGS list EXIT 0 STDOUT "hyper.*algebraic")
arcid_cli_test(list_json ARGS list --json EXIT 0 STDOUT "\"circle2\"")
arcid_cli_test(fit2d_exact_json
  ARGS fit2d --method hyper --input ${FIXTURES}/exact_circle.csv --json
  EXIT 0 STDOUT "\"status\": \"ok\".*\"radius\": (2\\.0|1\\.99999999999)")
# The centre (1, 1) to a few ulps: printed as 1.0 or 0.99999999999999…
arcid_cli_test(fit2d_stdin ARGS fit2d --method kasa --json STDIN ${FIXTURES}/exact_circle.csv
  EXIT 0 STDOUT "\"center\": \\[[^]]*(1\\.0|0\\.99999999999999)")
arcid_cli_test(fit2d_collinear_status
  ARGS fit2d --method hyper --input ${FIXTURES}/collinear.csv --json
  EXIT 1 STDOUT "\"status\": \"degenerate_input\"")
arcid_cli_test(fit2d_too_few ARGS fit2d --method hyper --input ${FIXTURES}/two_points.csv
  EXIT 1 STDOUT "too_few_points")
arcid_cli_test(fit2d_header_only ARGS fit2d --method hyper --input ${FIXTURES}/header_only.csv
  EXIT 2 STDERR "header_only\\.csv: no data rows \\(a header only\\)")
arcid_cli_test(fit2d_empty_stdin ARGS fit2d --method hyper STDIN ${FIXTURES}/empty.csv
  EXIT 2 STDERR "<stdin>: no data rows")
arcid_cli_test(fit2d_malformed_line
  ARGS fit2d --method hyper --input ${FIXTURES}/malformed.csv
  EXIT 2 STDERR "malformed\\.csv:4:")
arcid_cli_test(fit2d_missing_file ARGS fit2d --method hyper --input /nonexistent.csv
  EXIT 2 STDERR "cannot open \\(no such file\\)" REJECT ":0:")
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
arcid_cli_test(ankle_nan_uncertainty ARGS ankle workspace --uncertainty-sd nan EXIT 2
  STDERR "--uncertainty-sd: 'nan' is not a finite number in \\[0, 10\\]")

# arcid robot: design check (seed-mode numbers), tuning of the example patient, trajectories.
arcid_cli_test(robot_design_json ARGS robot design --json --step-deg 2 EXIT 0
  STDOUT "\"leg_length_m\": \\[.*\"seed_mode\": {.*\"min_actuator_force_N\": 674\\.[5-9].*\"min_actuator_speed_mps\": 2\\.09.*\"constrained_mode\": {.*\"min_actuator_force_N\": null.*\"singular_inside_workspace\": true.*\"seed\": {")
arcid_cli_test(robot_design_text ARGS robot design --reading S EXIT 0
  STDOUT "reading S.*leg length.*675.*singular inside workspace +yes")
arcid_cli_test(robot_needs_subcommand ARGS robot EXIT 2 STDERR "subcommand")
arcid_cli_test(robot_design_bad_reading ARGS robot design --reading X EXIT 2 STDERR "unknown STJ reading")
arcid_cli_test(robot_tune_example
  ARGS robot tune --axes ${DATA}/robot_patient_axes.json --json --step-deg 2
  EXIT 0 STDOUT "\"status\": \"ok\".*\"d1_m\": 0\\.04500000.*\"d2_m\": 0\\.07999999.*\"angle_deg\": 6\\.0000.*\"angle_deg\": 5\\.0000.*\"design\": {")
arcid_cli_test(robot_tune_ankle_model ARGS robot tune --ankle-model --step-deg 2
  EXIT 1 STDOUT "status +clamped")
arcid_cli_test(robot_tune_missing_file ARGS robot tune --axes /nonexistent.json
  EXIT 2 STDERR "cannot open")
arcid_cli_test(robot_tune_no_axes ARGS robot tune --axes ${FIXTURES}/exact_circle.csv
  EXIT 2 STDERR "not valid JSON")
arcid_cli_test(robot_trajectory_csv ARGS robot trajectory --duration 0.5 EXIT 0
  STDOUT "^time_s,theta_dp_deg,theta_ie_deg,omega_rad_s,leg1_m,leg2_m,leg1_velocity_mps,leg2_velocity_mps,force1_N,force2_N,det_jq_m2\n0,-5,0,")
arcid_cli_test(robot_trajectory_too_fast ARGS robot trajectory --dp-frequency 3 --json EXIT 1
  STDERR "\"status\": \"too_fast\"")
arcid_cli_test(robot_tune_sole_landmarks
  ARGS robot tune --axes ${FIXTURES}/robot_axes_sole_landmarks.json --json --step-deg 2
  EXIT 0 STDOUT "\"status\": \"ok\".*\"d1_m\": 0\\.04500000.*\"d2_m\": 0\\.07999999")

# fit3d and identify (3D plane and circle fits, two-axis identification).
arcid_cli_test(list_3d ARGS list EXIT 0 STDOUT "tsvd-gn.*projected:hyper.*geometric3d")
arcid_cli_test(list_json_3d ARGS list --json EXIT 0
  STDOUT "\"plane\": \\[.*\"name\": \"svd\".*\"circle3\": \\[.*\"name\": \"constrained\"")
arcid_cli_test(fit3d_exact_json
  ARGS fit3d --plane svd --circle geometric3d --input ${FIXTURES}/exact_circle3.csv --json
  EXIT 0 STDOUT "\"status\": \"ok\".*\"plane\": {[^}]*\"normal\".*\"offset\".*\"circle\": {[^}]*\"center\": \\[[^]]*(10\\.0|9\\.9999)[^]]*(20\\.0|19\\.9999)[^]]*(30\\.0|29\\.9999)[^]]*\\].*\"radius\": (5\\.0|4\\.99999999)[^}]*}.*\"observability\": {[^}]*\"singular_values\": \\[.*\"rank\": 6,[^}]*\"noise_amplification_index\"")
arcid_cli_test(fit3d_plane_gauge_json
  ARGS fit3d --plane tsvd-gn --circle projected:kasa --input ${FIXTURES}/exact_circle3.csv --json
  EXIT 0 STDOUT "\"plane_observability\": {[^}]*\"rank\": 3,")
arcid_cli_test(fit3d_constrained_stdin ARGS fit3d --plane lm --circle constrained --json
  STDIN ${FIXTURES}/exact_circle3.csv EXIT 0 STDOUT "\"status\": \"ok\"")
arcid_cli_test(fit3d_text ARGS fit3d --input ${FIXTURES}/exact_circle3.csv
  EXIT 0 STDOUT "status +ok.*radius +(5|4\\.99999999)")
arcid_cli_test(fit3d_collinear_status
  ARGS fit3d --plane svd --circle geometric3d --input ${FIXTURES}/collinear3.csv --json
  EXIT 1 STDOUT "\"status\": \"degenerate_input\"")
arcid_cli_test(fit3d_too_few ARGS fit3d --circle projected:hyper --input ${FIXTURES}/two_points3.csv
  EXIT 1 STDOUT "too_few_points")
arcid_cli_test(fit3d_malformed_line ARGS fit3d --input ${FIXTURES}/malformed3.csv
  EXIT 2 STDERR "malformed3\\.csv:4:")
arcid_cli_test(fit3d_unknown_plane ARGS fit3d --plane nope --input ${FIXTURES}/exact_circle3.csv
  EXIT 2 STDERR "unknown plane method")
arcid_cli_test(fit3d_unknown_circle ARGS fit3d --circle projected:nope
  --input ${FIXTURES}/exact_circle3.csv EXIT 2 STDERR "unknown 3D circle method")
arcid_cli_test(identify_json
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --json
  EXIT 0 STDOUT "\"status\": \"ok\".*\"axes\": {[^{]*\"uaj\": {[^}]*\"point\": \\[[^]]*\\],[^}]*\"direction\": \\[[^]]*\\][^}]*},[^{]*\"stj\": {[^}]*\"point\".*\"angle_deg\": (90\\.0|89\\.99999).*\"distance\": (12\\.0|11\\.99999).*\"rows\".*\"observability\"")
arcid_cli_test(identify_methods_text
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --plane tsvd-gn
  --circle constrained
  EXIT 0 STDOUT "status +ok.*angle +(90|89\\.99999).*D-H UAJ->STJ")
arcid_cli_test(identify_feeds_robot_tune_layout
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --json
  EXIT 0 STDOUT "\"uaj\": {\n *\"point\": \\[\n *(-?0\\.0|-?[0-9.e-]+)")
arcid_cli_test(identify_failed_arc
  ARGS identify --dp ${FIXTURES}/collinear3.csv --ie ${FIXTURES}/ankle_ie.csv --json
  EXIT 1 STDOUT "\"status\": \"degenerate_input\"")
arcid_cli_test(identify_malformed
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/malformed3.csv
  EXIT 2 STDERR "malformed3\\.csv:4:")
arcid_cli_test(identify_missing_option ARGS identify --dp ${FIXTURES}/ankle_dp.csv
  EXIT 2 STDERR "ie")
arcid_cli_test(identify_bad_neutral
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --neutral-index 99
  EXIT 2 STDERR "neutral-index")

# Every input checked: numeric options, frames, exit codes and messages, progress, point files.
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK}/existing_dir)
add_test(NAME cli.identify_to_robot_tune COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:arcid>
  -DFIXTURES=${FIXTURES} -DWORK=${WORK} -P ${CMAKE_CURRENT_SOURCE_DIR}/identify_to_tune.cmake)
arcid_cli_test(robot_tune_identify_output_needs_frame
  ARGS robot tune --axes ${FIXTURES}/identified_digitizer_axes.json EXIT 2
  STDERR "digitizer.s frame, not the sole frame.*sole_T_input.*heel.*--frame FILE")
arcid_cli_test(robot_tune_bad_frame
  ARGS robot tune --axes ${FIXTURES}/identified_digitizer_axes.json --frame ${FIXTURES}/exact_circle.csv
  EXIT 2 STDERR "exact_circle\\.csv: not valid JSON")
arcid_cli_test(robot_tune_missing_axes_says_why ARGS robot tune --axes ${FIXTURES}
  EXIT 2 STDERR "cannot open .*fixtures \\(is a directory\\)")
arcid_cli_test(identify_same_arc_twice
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_dp.csv
  EXIT 1 STDOUT "status +degenerate_input \\(the two arcs give the same axis")
arcid_cli_test(identify_three_point_arc
  ARGS identify --dp ${FIXTURES}/three_points3.csv --ie ${FIXTURES}/ankle_ie.csv
  EXIT 0 STDOUT "status +ok \\(both axes identified, without uncertainties: an arc of 3 points")
arcid_cli_test(identify_failed_fit_dh_nan
  ARGS identify --dp ${FIXTURES}/collinear3.csv --ie ${FIXTURES}/ankle_ie.csv
  EXIT 1 STDOUT "D-H UAJ->STJ  theta -?nan")
arcid_cli_test(identify_negative_neutral
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --neutral-index -5
  EXIT 2 STDERR "--neutral-index: '-5' is not an integer in \\[-1, ")
arcid_cli_test(identify_empty_input_name ARGS identify --dp '' --ie ${FIXTURES}/ankle_ie.csv SHELL
  EXIT 2 STDERR "--dp: empty name")
arcid_cli_test(fit2d_empty_input_name ARGS fit2d --method hyper --input '' SHELL EXIT 2
  STDERR "--input: empty name")
arcid_cli_test(fit2d_terminal_prints_usage ARGS fit2d --method hyper TTY EXIT 2
  STDOUT "standard input is a terminal.*Usage:.*--input")
arcid_cli_test(fit3d_columns_units_tab
  ARGS fit3d --input ${FIXTURES}/patient_dp.tsv --columns 2,3,4 --units mm --json EXIT 0
  STDOUT "\"status\": \"ok\".*\"length_unit\": \"mm\"")
arcid_cli_test(fit2d_columns_by_name_semicolon
  ARGS fit2d --method hyper --input ${FIXTURES}/marker_export.csv --columns u,v --units in
  EXIT 0 STDOUT "radius +(2|1\\.99999|2\\.00000)[^\n]*\nunit +in")
arcid_cli_test(fit2d_unknown_column
  ARGS fit2d --method hyper --input ${FIXTURES}/marker_export.csv --columns u,q
  EXIT 2 STDERR "no column 'q' in the header \\(t, u, v\\)")
arcid_cli_test(robot_design_tiny_step ARGS robot design --step-deg 1e-6 EXIT 2
  STDERR "--step-deg: '1e-6' is not a finite number in \\[0\\.05, 10\\]")
arcid_cli_test(robot_design_nan_step ARGS robot design --step-deg nan EXIT 2 STDERR "--step-deg")
arcid_cli_test(robot_design_zero_step ARGS robot design --step-deg 0 EXIT 2 STDERR "--step-deg")
arcid_cli_test(robot_design_negative_torque ARGS robot design --torque -5 EXIT 2
  STDERR "--torque: '-5' is not a finite number in \\(0, ")
arcid_cli_test(robot_design_findings_from_seed_values ARGS robot design --step-deg 2 EXIT 0
  STDOUT "reproduces the seed's 675 N and 2.1 m/s")
arcid_cli_test(robot_trajectory_no_unused_options ARGS robot trajectory --step-deg 2 EXIT 2
  STDERR "step-deg")
arcid_cli_test(robot_trajectory_help ARGS robot trajectory --help EXIT 0
  STDOUT "--rate" REJECT "--torque|--step-deg")
arcid_cli_test(robot_trajectory_rate_zero ARGS robot trajectory --rate 0 EXIT 2 STDERR "--rate")
arcid_cli_test(robot_trajectory_too_many_samples
  ARGS robot trajectory --rate 1e6 --duration 100 EXIT 2 STDERR "invalid exercise")
arcid_cli_test(robot_trajectory_out_directory
  ARGS robot trajectory --duration 0.5 --out ${WORK}/existing_dir EXIT 2
  STDERR "existing_dir: is a directory" NO_GLOB "${WORK}/existing_dir.tmp*")
arcid_cli_test(run_zero_trials ARGS run fitter-comparison --trials 0 EXIT 2
  STDERR "--trials: '0' is not an integer in \\[1, 1000000000\\]")
arcid_cli_test(run_negative_trials ARGS run fitter-comparison --trials -5 EXIT 2 STDERR "--trials")
arcid_cli_test(run_negative_threads ARGS run fitter-comparison --threads -3 EXIT 2
  STDERR "--threads: '-3' is not an integer in \\[1, 1024\\]")
arcid_cli_test(run_negative_seed ARGS run fitter-comparison --seed -1 EXIT 2
  STDERR "--seed: '-1' is not an integer in \\[0, 18446744073709551615\\]")
arcid_cli_test(run_without_name ARGS run EXIT 2
  STDERR "name an experiment.*fitter-comparison.*robot-design")
arcid_cli_test(version ARGS --version EXIT 0 STDOUT "^arcid [0-9]+\\.[0-9]+\\.[0-9]+ \\(revision [^ ]+")
arcid_cli_test(list_columns_apart ARGS list EXIT 0 STDOUT "chernov-lesort +geometric"
  REJECT "chernov-lesortgeometric")
arcid_cli_test(report_no_experiment_output ARGS report --in ${WORK}/no_such_folder EXIT 2
  STDERR "no_such_folder is not a folder: expected a folder holding one folder per experiment"
  NO_GLOB "${WORK}/no_such_folder")
arcid_cli_test(report_single_run_folder ARGS report --in ${PROJECT_SOURCE_DIR}/tests/reports/fixture/robot-design
  --out ${WORK}/single_report EXIT 2 STDERR "one experiment's output folder"
  NO_GLOB "${WORK}/single_report")
arcid_cli_test(report_empty_folder ARGS report --in ${WORK}/existing_dir EXIT 2
  STDERR "holds no experiment output" NO_GLOB "${WORK}/existing_dir/report")
# arcid axis: joint-axis methods on marker trajectories (exact hinge: direction (0.3,-0.9,0.2)
# normalised = (0.3094..., -0.9283..., 0.2063...)).
arcid_cli_test(list_axis ARGS list EXIT 0 STDOUT "Joint-axis methods.*two-axis.*arc:svd\\+geometric3d")
arcid_cli_test(list_axis_json ARGS list --json EXIT 0 STDOUT "\"axis\": \\[.*\"name\": \"sara\".*\"pose_based\": true")
arcid_cli_test(axis_gl_csv_json
  ARGS axis --method gl --distal ${FIXTURES}/hinge_distal.csv --json
  EXIT 0 STDOUT "\"method\": \"gl\".*\"status\": \"ok\".*\"axis\": {.*\"point\".*\"direction\": \\[[^]]*0\\.3094263738[^]]*-0\\.928279121.*\"diagnostics\": {.*\"hinge_index\".*\"units\": {[^}]*\"length\": \"input\"")
arcid_cli_test(axis_sara_trc_proximal
  ARGS axis --method sara --distal ${FIXTURES}/hinge_distal.trc --proximal ${FIXTURES}/hinge_proximal.csv --json
  EXIT 0 STDOUT "\"status\": \"ok\".*0\\.3094263738.*\"proximal_pose_condition\".*\"length\": \"mm\"")
arcid_cli_test(axis_arc_text
  ARGS axis --method arc:svd+geometric3d --distal ${FIXTURES}/hinge_distal.csv --markers toe
  EXIT 0 STDOUT "status +ok.*axis  direction +0\\.3094263738")
arcid_cli_test(axis_reference
  ARGS axis --method mfha --distal ${FIXTURES}/hinge_distal.csv --reference 120,-80,310 --json
  EXIT 0 STDOUT "\"point\": \\[[^]]*119\\.99999999[0-9]*|\"point\": \\[[^]]*120\\.0000000")
arcid_cli_test(axis_two_axis
  ARGS axis --method two-axis --distal ${FIXTURES}/two_axis_distal.csv --json
  EXIT 0 STDOUT "\"axes\": {.*\"first\": {.*0\\.3094263738.*\"second\": {.*0\\.8197048313.*\"dh\": {.*\"alpha\".*\"rms_residual\"")
arcid_cli_test(axis_too_few_markers
  ARGS axis --method sara --distal ${FIXTURES}/hinge_distal.csv --markers heel,toe --json
  EXIT 1 STDOUT "\"status\": \"too_few_points\"")
arcid_cli_test(axis_malformed ARGS axis --method gl --distal ${FIXTURES}/malformed_markers.csv
  EXIT 2 STDERR "malformed_markers\\.csv:3:")
arcid_cli_test(axis_frame_mismatch
  ARGS axis --method gl --distal ${FIXTURES}/hinge_distal.csv --proximal ${FIXTURES}/hinge_proximal_short.csv
  EXIT 2 STDERR "12 frames.*11")
arcid_cli_test(axis_unknown_method ARGS axis --method nope --distal ${FIXTURES}/hinge_distal.csv
  EXIT 2 STDERR "unknown axis method")
arcid_cli_test(axis_unknown_marker
  ARGS axis --method gl --distal ${FIXTURES}/hinge_distal.csv --markers heel,nose
  EXIT 2 STDERR "unknown marker 'nose'")
arcid_cli_test(axis_bad_reference
  ARGS axis --method gl --distal ${FIXTURES}/hinge_distal.csv --reference 1,2
  EXIT 2 STDERR "--reference")
include(${CMAKE_CURRENT_SOURCE_DIR}/json_contract.cmake)
