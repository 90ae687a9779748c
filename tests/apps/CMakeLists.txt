# CLI contract tests: exit codes, JSON fields, line-numbered input errors (docs/conventions.md §4).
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
# The centre (1, 1) to a few ulps: printed as 1.0 or 0.99999999999999…
arcid_cli_test(fit2d_stdin ARGS fit2d --method kasa --json STDIN ${FIXTURES}/exact_circle.csv
  EXIT 0 STDOUT "\"center\": \\[[^]]*(1\\.0|0\\.99999999999999)")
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
  STDOUT "^t_s,theta_dp_deg,theta_ie_deg,omega_rad_s,L1_m,L2_m,Ldot1_mps,Ldot2_mps,tau1_N,tau2_N,det_jq_m2\n0,-5,0,")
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
