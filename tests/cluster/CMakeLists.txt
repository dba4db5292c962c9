# Slurm, proven (docs/cluster.md): a single-node Slurm started by the test itself runs the documented array job of 4
# shards and the merge job, whose results.csv must equal a single-machine comparison. Needs root and Debian's
# slurm-wlm and munge (scripts/lib.sh installs them); skipped, saying why, where it cannot run.
add_test(NAME cluster.slurm_array_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_merge.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:pathlab>)
set_tests_properties(cluster.slurm_array_merge PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 180)
