# End to end, two digitized arcs to robot settings: `arcid identify --json` on the patient's
# arcs (a tab-separated digitizer export, coordinate columns chosen by name), then
# `arcid robot tune` on its output, which must refuse without the sole frame and, given it,
# recover the settings the patient was made with (D1 = 45 mm, D2 = 80 mm).
set(axes ${WORK}/identified_axes.json)
execute_process(COMMAND ${PROGRAM} identify --dp ${FIXTURES}/patient_dp.tsv
  --ie ${FIXTURES}/patient_ie.tsv --columns x_mm,y_mm,z_mm --units mm --json
  RESULT_VARIABLE rc OUTPUT_FILE ${axes} ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "identify: exit ${rc}: ${err}")
endif()
execute_process(COMMAND ${PROGRAM} robot tune --axes ${axes} --json --step-deg 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not the sole frame.*--frame" OR NOT out STREQUAL "")
  message(FATAL_ERROR "tune without the frame: exit ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${PROGRAM} robot tune --axes ${axes} --frame ${FIXTURES}/patient_frame.json
  --json --step-deg 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# The arcs are noiseless (10 significant digits): the settings come back to ~1e-9 m.
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"status\": \"ok\".*\"d1_m\": 0\\.04500000.*\"d2_m\": 0\\.0(8000000|7999999)")
  message(FATAL_ERROR "tune with the frame: exit ${rc}\n${out}\n${err}")
endif()
