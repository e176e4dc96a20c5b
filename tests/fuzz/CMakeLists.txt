# libFuzzer targets, one per loader family (MVREID_FUZZ=ON, clang only). Each also runs in
# CTest for a bounded number of executions over its seed corpus: real files from ../shared
# and the malformed corpus; crashes found become cases in tests/data/malformed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MVREID_FUZZ needs clang (configure with the asan preset)")
endif()

set(MVREID_FUZZ_RUNS 3000 CACHE STRING "Executions per fuzz target in CTest")
set(malformed ${CMAKE_SOURCE_DIR}/tests/data/malformed)

function(mvreid_fuzz_target name)
  cmake_parse_arguments(F "" "" "SEEDS;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Seeds are copied into a fresh working corpus so the fuzzer never writes into the sources or ../shared.
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> -DRUNS=${MVREID_FUZZ_RUNS}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}-corpus "-DSEEDS=${F_SEEDS}"
            -P ${CMAKE_SOURCE_DIR}/cmake/RunFuzzer.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

mvreid_fuzz_target(fuzz_calibration LIBS mvreid_calibration SEEDS
  ${malformed}/calibration
  ${MVREID_SHARED_DIR}/data/campus/calibration_campus.json
  ${MVREID_SHARED_DIR}/data/pose2sim-demo/single-person/calibration/Calib.qca.txt
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/calibration_two_cameras.toml)

mvreid_fuzz_target(fuzz_parts_model LIBS mvreid_pose SEEDS
  ${MVREID_SHARED_DIR}/models/BUFFY_model.mat ${malformed}/model)

mvreid_fuzz_target(fuzz_dataset LIBS mvreid_detection SEEDS ${malformed}/dataset ${malformed}/annotations
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/detections_openpose_body_25b.json)
mvreid_fuzz_target(fuzz_detections LIBS mvreid_detection mvreid_calibration SEEDS
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/detections_openpose_body_25b.json
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/detections_coco_results.json
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/detections_dlc_cam1.csv
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/calibration_easymocap.yml
  ${CMAKE_SOURCE_DIR}/tests/data/fuzz-seeds/calibration_jarvis_cam1.yaml
  ${MVREID_SHARED_DIR}/data/pose2sim-demo/single-person/pose/cam01_json/cam01.0000.json)

mvreid_fuzz_target(fuzz_index_list LIBS mvreid_util SEEDS ${malformed}/index_lists)

mvreid_fuzz_target(fuzz_fusion_results LIBS mvreid_fusion SEEDS ${malformed}/results
  ${malformed}/outputs/recording/fused.json)

mvreid_fuzz_target(fuzz_point_files LIBS mvreid_geometry SEEDS ${malformed}/points)

mvreid_fuzz_target(fuzz_image_header LIBS mvreid_util SEEDS ${malformed}/images
  ${malformed}/dataset/valid/images ${MVREID_SHARED_DIR}/pbd-reference/im0110.png
  ${MVREID_SHARED_DIR}/data/parse/im0101.jpg)

mvreid_fuzz_target(fuzz_rosbag LIBS mvreid_rosbag SEEDS ${malformed}/rosbag)

file(GLOB extra_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cmake)
foreach(f ${extra_targets})
  include(${f})
endforeach()
