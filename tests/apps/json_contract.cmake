# CLI contract tests on numbers parsed from the JSON output (check_json.py), on fixtures whose
# coordinates differ (a swapped x/y or a dropped component shows), and a test for each public
# option that had none. Included from tests/apps/CMakeLists.txt.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(JSON_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_json.py)

function(arcid_json_test name)
  cmake_parse_arguments(J "" "EXIT;STREAM" "ARGS;CHECKS" ${ARGN})
  set(stream)
  if(J_STREAM)
    set(stream --stream ${J_STREAM})
  endif()
  add_test(NAME cli.json.${name}
    COMMAND ${Python3_EXECUTABLE} ${JSON_CHECK} ${J_EXIT} ${stream} ${J_CHECKS}
            -- $<TARGET_FILE:arcid> ${J_ARGS})
endfunction()

# Exact circle of centre (1, −2), radius 5 through six lattice points: every method recovers it
# to rounding (1e-12 is ~1e4 ulp of the coordinates).
foreach(method hyper kasa taubin pratt riemann lm trust-region chernov-lesort karimaki)
  arcid_json_test(fit2d_offset_${method}
    ARGS fit2d --method ${method} --input ${FIXTURES}/exact_circle_offset.csv --json EXIT 0
    CHECKS status==ok center.0=1:1e-12 center.1=-2:1e-12 radius=5:1e-12 rms_residual=0:1e-12)
endforeach()
# 3D: centre (10, 20, 30), radius 5, every coordinate different.
arcid_json_test(fit3d_exact_numbers
  ARGS fit3d --plane svd --circle geometric3d --input ${FIXTURES}/exact_circle3.csv --json EXIT 0
  CHECKS circle.center.0=10:1e-9 circle.center.1=20:1e-9 circle.center.2=30:1e-9
         circle.radius=5:1e-9 status==ok)

# robot design: the requirements scale the needs linearly (force ∝ torque, speed ∝ ω).
arcid_json_test(robot_design_requirements
  ARGS robot design --json --step-deg 2 --torque 100 --angular-velocity 5 EXIT 0
  CHECKS requirements.ankle_torque_Nm=100 requirements.angular_velocity_rad_s=5
         seed_mode.min_actuator_force_N=337.333:0.001 seed_mode.min_actuator_speed_mps=1.04809:1e-5)
arcid_json_test(robot_design_reading_p
  ARGS robot design --json --step-deg 2 --reading P EXIT 0
  CHECKS reading==P constrained_mode.singular_inside_workspace==true
         constrained_mode.min_actuator_force_N==null)
# robot tune: --no-clamp keeps the exact setting outside the range and says so (status
# out_of_range, exit 1; the clamped run gives D1 = 0.035 m, status clamped, exit 1); an axes file
# without "units" is read in --units.
arcid_json_test(robot_tune_no_clamp
  ARGS robot tune --ankle-model --step-deg 2 --no-clamp --json EXIT 1
  CHECKS status==out_of_range d1_m=-0.0078907:1e-6 d2_m=0.0576163:1e-6 d1_exact_m=-0.0078907:1e-6)
arcid_json_test(robot_tune_clamped
  ARGS robot tune --ankle-model --step-deg 2 --json EXIT 1
  CHECKS status==clamped d1_m=0.035:1e-12 d1_exact_m=-0.0078907:1e-6)
arcid_json_test(robot_tune_units_mm
  ARGS robot tune --axes ${FIXTURES}/robot_patient_axes_no_units.json --units mm --step-deg 2
       --json EXIT 0
  CHECKS status==ok d1_m=0.045:1e-8 d2_m=0.08:1e-8)
arcid_json_test(robot_tune_units_m
  ARGS robot tune --axes ${FIXTURES}/robot_patient_axes_no_units.json --units m --step-deg 2
       --json EXIT 1
  CHECKS status==clamped)
# robot trajectory: the exercise options reach the samples (CSV: first data row).
arcid_cli_test(robot_trajectory_options
  ARGS robot trajectory --dp-center -20 --dp-amplitude 10 --dp-frequency 0.5 --ie-center 5
       --ie-amplitude 0 --duration 0.01 --rate 100 --d1 0.0483 --d2 0.0729
       --uaj-torque 0 --stj-torque 0
  EXIT 0 STDOUT "\n0,-20,5,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[-0-9.e]+,[-0-9.e]+,-?0,-?0,")
# run --list names every experiment; identify with a valid --neutral-index.
arcid_cli_test(run_list ARGS run --list EXIT 0
  STDOUT "fitter-comparison.*noise-arc-sweep.*identification.*ankle-workspace")
arcid_json_test(identify_neutral_index
  ARGS identify --dp ${FIXTURES}/ankle_dp.csv --ie ${FIXTURES}/ankle_ie.csv --neutral-index 0
       --json EXIT 0
  CHECKS status==ok angle_deg=90:1e-9 distance=12:1e-9 neutral_marker.0=19.072161531727:1e-9
         neutral_marker.1=60.1308823645566:1e-9 neutral_marker.2=-30.0981617734174:1e-9)
# Options by name (docs/conventions.md §5.3): --option reaches the fit (lm takes 5 iterations on
# this noisy arc, so a cap of 1 stops it) and is echoed with the options the fit ran with; a
# variant starts from its own; projected:<m> takes m's; a mistake is a usage error (exit 2).
arcid_json_test(fit2d_option_caps
  ARGS fit2d --method lm --input ${FIXTURES}/noisy_arc.csv --option max_iterations=1
       --option initial_lambda=1 --json EXIT 1
  CHECKS status==max_iterations iterations=1 options.max_iterations=1 options.initial_lambda=1
         options.start==hyper)
arcid_json_test(fit2d_option_variant
  ARGS fit2d --method lm:kasa-start --input ${FIXTURES}/noisy_arc.csv --json EXIT 0
  CHECKS status==ok options.start==kasa options.max_iterations=100)
arcid_json_test(fit3d_options
  ARGS fit3d --plane tsvd-gn --plane-option relative_threshold=1e-6 --circle projected:lm
       --circle-option max_iterations=1 --input ${FIXTURES}/noisy_arc3.csv --json EXIT 1
  CHECKS status==max_iterations iterations=1 circle_options.max_iterations=1
         plane_options.relative_threshold=1e-6 plane_options.column_scaling==true)
arcid_cli_test(fit2d_option_unknown
  ARGS fit2d --method lm --input ${FIXTURES}/noisy_arc.csv --option max_iter=1
  EXIT 2 STDERR "method 'lm': no option 'max_iter' \\(its options: start, max_iterations")
arcid_cli_test(fit2d_option_type
  ARGS fit2d --method lm --input ${FIXTURES}/noisy_arc.csv --option max_iterations=1.5
  EXIT 2 STDERR "option 'max_iterations' must be an integer in the range of int, got the number 1.5")
arcid_cli_test(fit2d_option_not_name_value
  ARGS fit2d --method hyper --input ${FIXTURES}/noisy_arc.csv --option correction
  EXIT 2 STDERR "--option 'correction' is not NAME=VALUE")
arcid_cli_test(fit3d_option_choice
  ARGS fit3d --circle projected:lm --circle-option start=nowhere
       --input ${FIXTURES}/noisy_arc3.csv
  EXIT 2 STDERR "method 'projected:lm': option 'start' must be one of hyper, taubin, kasa, pratt")
arcid_json_test(fit2d_option_out_of_range
  ARGS fit2d --method lm --input ${FIXTURES}/noisy_arc.csv --option max_iterations=0 --json
       EXIT 1
  CHECKS status==invalid_options)
arcid_json_test(list_options
  ARGS list --json EXIT 0
  CHECKS circle2.6.name==lm circle2.6.options.0.name==start circle2.6.options.0.default==hyper
         circle2.6.options.0.choices.2==kasa circle2.6.options.1.name==max_iterations
         circle2.6.options.1.type==int circle2.6.options.1.default=100 plane.1.options.1.type==bool
         circle2.2.options.1.name==noise_sigma circle2.2.options.1.default==nan)
# A non-finite value is echoed as text that --option reads back.
arcid_json_test(axis_option_infinite
  ARGS axis --method bcls --distal ${FIXTURES}/hinge_distal.csv --option tolerance=inf --json
       EXIT 0
  CHECKS status==ok iterations=1 options.tolerance==inf)
# arcid axis --option: mfha's min_angle (radians) above the fixture's largest pair rotation leaves
# no pair; options are echoed; a method without options takes none.
arcid_json_test(axis_option_min_angle
  ARGS axis --method mfha --distal ${FIXTURES}/hinge_distal.csv --option min_angle=3 --json
       EXIT 1
  CHECKS status==degenerate_input options.min_angle=3)
arcid_json_test(axis_option_echo
  ARGS axis --method bcls --distal ${FIXTURES}/hinge_distal.csv --option tolerance=1e-9 --json
       EXIT 0
  CHECKS status==ok options.tolerance=1e-9 options.max_iterations=1000)
arcid_cli_test(axis_option_none
  ARGS axis --method sara --distal ${FIXTURES}/hinge_distal.csv --option max_iterations=3
  EXIT 2 STDERR "method 'sara': no option 'max_iterations' \\(it takes none\\)")
# arc:<plane>+<circle> takes its plane method's options as plane.<name>, its circle method's as
# circle.<name>.
arcid_cli_test(axis_option_arc_prefixes
  ARGS axis --method arc:lm+geometric3d --distal ${FIXTURES}/hinge_distal.csv --markers toe
       --option plane.column_scaling=false --option circle.max_iterations=7 --json
  EXIT 0 STDOUT "\"options\": {[^}]*\"plane.column_scaling\": false[^}]*\"circle.max_iterations\": 7")
arcid_cli_test(axis_option_arc_unprefixed
  ARGS axis --method arc:svd+geometric3d --distal ${FIXTURES}/hinge_distal.csv
       --option max_iterations=7
  EXIT 2 STDERR "no option 'max_iterations' \\(its options: circle\\.max_iterations\\)")
