# Runs examples/paraview/render_run.py with pvbatch on a small transient run, on an X display
# of its own (examples/paraview/headless.sh). Fails where pvbatch or Xvfb is missing: scripts/setup.sh
# installs them.
find_program(PVBATCH pvbatch)
find_program(XVFB Xvfb)
if(NOT PVBATCH OR NOT XVFB)
  message(FATAL_ERROR "pvbatch or Xvfb not found: install the Debian packages paraview python3-paraview xvfb "
                      "(scripts/setup.sh does), or configure with -DTRESTLE_PARAVIEW_TESTS=OFF")
endif()
set(HEADLESS ${SOURCE}/examples/paraview/headless.sh)

set(out ${WORK}/render)
file(REMOVE_RECURSE ${out})
execute_process(COMMAND ${TRESTLE} transient ${SOURCE}/examples/moving-force/beam.xml --out ${out} --paraview-every 40
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "trestle transient failed (${rc})")
endif()
execute_process(COMMAND ${HEADLESS} ${PVBATCH} ${SOURCE}/examples/paraview/render_run.py ${out}/paraview
                        --screenshot ${out}/shot.png --size 640 360
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS ${out}/shot.png)
  message(FATAL_ERROR "render_run.py failed (${rc}):\n${log}")
endif()
file(SIZE ${out}/shot.png bytes)
if(bytes LESS 5000)
  message(FATAL_ERROR "render_run.py wrote a ${bytes}-byte image: nothing drawn?")
endif()
