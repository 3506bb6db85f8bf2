# Runs examples/paraview/render_run.py with pvbatch, on an X display of its own
# (examples/paraview/headless.sh), and looks at the pictures (tests/check_pictures.py): the seed
# lab crossing from the default camera at its peak, from the side, every frame, its envelope
# and the state file's view; the lab plate's second mode. Fails where pvbatch or Xvfb is missing:
# scripts/setup.sh installs them.
find_program(PVBATCH pvbatch)
find_program(XVFB Xvfb)
find_program(PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's, with matplotlib
if(NOT PVBATCH OR NOT XVFB)
  message(FATAL_ERROR "pvbatch or Xvfb not found: install the Debian packages paraview python3-paraview xvfb "
                      "(scripts/setup.sh does), or configure with -DTRESTLE_PARAVIEW_TESTS=OFF")
endif()
set(HEADLESS ${SOURCE}/examples/paraview/headless.sh)
set(RENDER ${SOURCE}/examples/paraview/render_run.py)
set(CHECK ${SOURCE}/tests/check_pictures.py)
set(out ${WORK}/render)
file(REMOVE_RECURSE ${out})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    string(REGEX REPLACE "\n[^\n]*0x[0-9a-f]+[^\n]*" "" log "${log}")  # ParaView's stack trace
    message(FATAL_ERROR "${what} failed (${rc}):\n${log}")
  endif()
  message("${log}")
endfunction()

# The lab crossing, 46 frames; the midspan history gives the time of the largest deflection.
run("trestle run" ${TRESTLE} run ${SOURCE}/examples/seed-lab/lab-crossing.xml --out ${out}/lab
    --paraview-every 100 --vehicle-exaggeration 20)
set(pv ${out}/lab/paraview)
run("render_run.py (frames, peak, state)" ${HEADLESS} ${PVBATCH} ${RENDER} ${pv} --size 640 360
    --frames ${out}/frames --screenshot ${out}/oblique.png --state ${out}/view.pvsm)
run("render_run.py --view side" ${HEADLESS} ${PVBATCH} ${RENDER} ${pv} --size 640 360 --view side --time 2.0
    --screenshot ${out}/side.png)
run("render_run.py --envelope" ${HEADLESS} ${PVBATCH} ${RENDER} ${pv} --size 640 360 --envelope
    --screenshot ${out}/envelope.png)
# The state file opens the same view (what the GUI does with paraview --state=FILE).
file(WRITE ${out}/load_state.py "from paraview.simple import LoadState, GetActiveView, SaveScreenshot\n"
     "LoadState('${out}/view.pvsm')\n"
     "SaveScreenshot('${out}/state.png', GetActiveView(), ImageResolution=[640, 360])\n")
run("the state file" ${HEADLESS} ${PVBATCH} ${out}/load_state.py)
run("trestle modal" ${TRESTLE} modal ${SOURCE}/examples/seed-lab/lab-plate.xml --out ${out}/modal --modes 4)
run("render_run.py (mode 2)" ${HEADLESS} ${PVBATCH} ${RENDER} ${out}/modal/paraview --size 640 360 --time 2.25
    --screenshot ${out}/mode2.png)

run("the oblique picture" ${PYTHON3} ${CHECK} oblique ${out}/oblique.png)
run("the side picture" ${PYTHON3} ${CHECK} side ${out}/side.png)
run("the frames" ${PYTHON3} ${CHECK} frames ${out}/frames ${out}/lab/midspan.csv)
run("the envelope picture" ${PYTHON3} ${CHECK} envelope ${out}/envelope.png)
run("the state file's picture" ${PYTHON3} ${CHECK} same ${out}/oblique.png ${out}/state.png)
run("the mode picture" ${PYTHON3} ${CHECK} modes ${out}/mode2.png)
