# The parts-model cache's entry reader (core/pose/parts_model_cache), hostile bytes spliced into
# the entry of a real model; the seeds are the malformed models (any bytes will do).
mvreid_fuzz_target(fuzz_parts_model_cache LIBS mvreid_pose SEEDS
  ${MVREID_SHARED_DIR}/models/BUFFY_model.mat ${malformed}/model)
target_compile_definitions(fuzz_parts_model_cache PRIVATE
  MVREID_FUZZ_MODEL="${MVREID_SHARED_DIR}/models/BUFFY_model.mat")
