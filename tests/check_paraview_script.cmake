# Runs examples/paraview/render_run.py headless on a small transient run, when the machine has
# ParaView's pvbatch (with its Python modules) and xvfb-run; otherwise the test is skipped.
# Debian 12's python3-paraview conflicts with libvtk9-dev, so a build machine usually skips.
find_program(PVBATCH pvbatch)
find_program(XVFB_RUN xvfb-run)
if(NOT PVBATCH OR NOT XVFB_RUN)
  message("skipped: pvbatch or xvfb-run not found")
  return()
endif()
execute_process(COMMAND ${PVBATCH} -c "import paraview.simple" RESULT_VARIABLE has_python OUTPUT_QUIET ERROR_QUIET)
if(NOT has_python EQUAL 0)
  message("skipped: pvbatch cannot import paraview.simple (install python3-paraview)")
  return()
endif()

set(out ${WORK}/render)
file(REMOVE_RECURSE ${out})
execute_process(COMMAND ${TRESTLE} transient ${SOURCE}/examples/moving-force/beam.xml --out ${out} --paraview-every 40
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "trestle transient failed (${rc})")
endif()
execute_process(COMMAND ${XVFB_RUN} -a ${PVBATCH} ${SOURCE}/examples/paraview/render_run.py ${out}/paraview
                        --screenshot ${out}/shot.png --size 640 360
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS ${out}/shot.png)
  message(FATAL_ERROR "render_run.py failed (${rc}):\n${log}")
endif()
file(SIZE ${out}/shot.png bytes)
if(bytes LESS 5000)
  message(FATAL_ERROR "render_run.py wrote a ${bytes}-byte image: nothing drawn?")
endif()
