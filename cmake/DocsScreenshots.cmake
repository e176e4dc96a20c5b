# Renders the README's studio screenshots (cmake -P; driven by the docs-screenshots target):
# a fresh demo dataset with two fusion runs of the CLI in its runs/ folder (best detections and
# MRE+flip, so the studio opens on them and compares them), then mvreid-studio's screenshot mode
# once per picture, under xvfb-run when there is no display. Inputs: CLI, STUDIO (binaries),
# WORK (scratch folder), OUT; optional SHARED (the shared data) and EXAMPLE (annotations of the
# Panoptic demo) for the annotation shot.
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
file(MAKE_DIRECTORY "${WORK}/demo/runs")
foreach(run "1-best|--method;best" "2-mre-flip|--method;mre;--flip")
  string(REPLACE "|" ";" r "${run}")
  list(GET r 0 name)
  list(REMOVE_AT r 0)
  execute_process(COMMAND "${CLI}" fuse --dataset "${WORK}/demo" ${r} --output "${WORK}/demo/runs/${name}.json" --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mvreid fuse ${r} failed (${rc})")
  endif()
endforeach()

set(wrap "")
if("$ENV{DISPLAY}" STREQUAL "" AND "$ENV{WAYLAND_DISPLAY}" STREQUAL "")
  find_program(XVFB_RUN xvfb-run REQUIRED)
  set(wrap "${XVFB_RUN}" -a)
endif()

# name | frame-set | window size | --run | --panel ("-": none)
set(shots
  "studio|2|1366x768|-|-"
  "views|2|1366x768|-|views"
  "fusion|2|1500x900|-|fusion"
  "compare|2|1700x900|-|compare"
  "matching|2|1700x1000|matching|matching"
  "annotation-panel|0|1600x1000|-|annotation")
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

# Annotation on the real Panoptic demo (when the shared data is there): the import as a user
# makes it, three people, and the annotations of docs/examples (A half done: marked in two
# views, proposed in the other three).
if(DEFINED SHARED AND DEFINED EXAMPLE AND EXISTS "${SHARED}/data/panoptic-demo/camera_parameters.json")
  set(pan "${WORK}/panoptic")
  execute_process(COMMAND "${CLI}" import panoptic "${SHARED}/data/panoptic-demo" --cameras 00_03,00_06,00_12,00_13,00_23
                          --output "${pan}" --quiet RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mvreid import panoptic failed (${rc})")
  endif()
  foreach(person "grey T-shirt, beige shorts" "light blue hoodie, jeans" "dark sweater, beige trousers")
    execute_process(COMMAND "${CLI}" persons add --dataset "${pan}" --description "${person}" RESULT_VARIABLE rc OUTPUT_QUIET)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "mvreid persons add failed (${rc})")
    endif()
  endforeach()
  file(COPY_FILE "${EXAMPLE}" "${pan}/annotations.json")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "XDG_CONFIG_HOME=${WORK}/config" ${wrap} "${STUDIO}" --dataset "${pan}"
                          --frameset 0 --size 1600x1000 --language en --screenshot "${OUT}/annotation.png"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/annotation.png")
    message(FATAL_ERROR "screenshot annotation failed (${rc})")
  endif()
  message(STATUS "wrote ${OUT}/annotation.png")
else()
  message(WARNING "no Panoptic demo under SHARED: docs/screenshots/annotation.png not rendered")
endif()
