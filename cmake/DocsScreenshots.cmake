# Renders the README's studio screenshots (cmake -P; driven by the docs-screenshots target):
# a fresh demo dataset, then mvreid-studio's screenshot mode once per picture, under xvfb-run
# when there is no display. Inputs: CLI, STUDIO (binaries), WORK (scratch folder), OUT.
foreach(var CLI STUDIO WORK OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "DocsScreenshots.cmake: ${var} not set")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}" "${OUT}")
execute_process(COMMAND "${CLI}" demo --output "${WORK}/demo" --framesets 8 --quiet
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mvreid demo failed (${rc})")
endif()

set(wrap "")
if("$ENV{DISPLAY}" STREQUAL "" AND "$ENV{WAYLAND_DISPLAY}" STREQUAL "")
  find_program(XVFB_RUN xvfb-run REQUIRED)
  set(wrap "${XVFB_RUN}" -a)
endif()

# name | frame-set | window size | --run | --panel ("-": none)
set(shots
  "studio|2|1280x800|fusion|-"
  "views|2|1280x800|-|views"
  "fusion|2|1280x1150|fusion|fusion"
  "matching|2|1400x1350|fusion,matching|matching")
foreach(shot ${shots})
  string(REPLACE "|" ";" f "${shot}")
  list(GET f 0 name)
  list(GET f 1 frameset)
  list(GET f 2 size)
  list(GET f 3 run)
  list(GET f 4 panel)
  set(args --dataset "${WORK}/demo" --frameset ${frameset} --size ${size} --language en
           --screenshot "${OUT}/${name}.png")
  if(NOT run STREQUAL "-")
    list(APPEND args --run ${run})
  endif()
  if(NOT panel STREQUAL "-")
    list(APPEND args --panel ${panel})
  endif()
  # Settings (recent datasets, layout) stay in the scratch folder.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "XDG_CONFIG_HOME=${WORK}/config" ${wrap} "${STUDIO}" ${args}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/${name}.png")
    message(FATAL_ERROR "screenshot ${name} failed (${rc})")
  endif()
  message(STATUS "wrote ${OUT}/${name}.png")
endforeach()
