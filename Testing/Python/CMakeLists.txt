# pvbatch tests: each script runs with 1 and 2 MPI ranks where it says so.
find_program(PARAADAPT_PVBATCH pvbatch REQUIRED)
find_program(PARAADAPT_XVFB Xvfb)
set(plugin "$<TARGET_FILE:ParaAdapt>")
set(data "${PROJECT_SOURCE_DIR}/Data")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(mpi_flags ${MPIEXEC_NUMPROC_FLAG})
# Root (CI, containers) needs the first two flags; they are harmless otherwise.
# Without the third, Open MPI binds a 1- or 2-rank job's ranks to one core
# each, and the threaded tests' threads would share it.
set(mpi_extra --allow-run-as-root --oversubscribe --bind-to none)

# paraadapt_add_pvbatch_test(NAME script RANKS n [XVFB] ARGS ...)
function(paraadapt_add_pvbatch_test name script)
  cmake_parse_arguments(arg "XVFB" "RANKS" "ARGS" ${ARGN})
  set(command ${PARAADAPT_PVBATCH} "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${arg_ARGS})
  if(arg_RANKS GREATER 1)
    set(command ${MPIEXEC_EXECUTABLE} ${mpi_extra} ${MPIEXEC_NUMPROC_FLAG} ${arg_RANKS} ${command})
  endif()
  if(arg_XVFB)
    if(NOT PARAADAPT_XVFB)
      message(FATAL_ERROR "Xvfb is needed for the image tests (apt-get install xvfb)")
    endif()
    set(command "${CMAKE_CURRENT_SOURCE_DIR}/run-with-xvfb.sh" ${command})
  endif()
  add_test(NAME ${name} COMMAND ${command})
  set_tests_properties(${name} PROPERTIES LABELS "pvbatch" TIMEOUT 600)
endfunction()

foreach(ranks 1 2)
  paraadapt_add_pvbatch_test(Pvbatch.ConformityPragmatic.${ranks}ranks TestConformityReport.py
    RANKS ${ranks}
    ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${data}/pragmatic-cube-linear.stats.txt")
  paraadapt_add_pvbatch_test(Pvbatch.MainJob.${ranks}ranks TestMainJob.py
    RANKS ${ranks}
    ARGS ${plugin} "${data}/cube-linear-00.mesh" "${out}/MainJob${ranks}")
endforeach()
# The 2-rank partition must equal the 1-rank one, recorded by the first test.
paraadapt_add_pvbatch_test(Pvbatch.Partition.1ranks TestPartition.py RANKS 1
  ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/partition-digest.json")
paraadapt_add_pvbatch_test(Pvbatch.Partition.2ranks TestPartition.py RANKS 2
  ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/partition-digest.json" --compare)
set_tests_properties(Pvbatch.Partition.1ranks PROPERTIES FIXTURES_SETUP partition_digest)
set_tests_properties(Pvbatch.Partition.2ranks PROPERTIES FIXTURES_REQUIRED partition_digest
  FIXTURES_SETUP partition_pieces)
# The 2-rank run's pieces read back on one rank: the 1-rank partition again.
paraadapt_add_pvbatch_test(Pvbatch.PartitionOfPieces.1rank TestPartitionOfPieces.py RANKS 1
  ARGS ${plugin} "${out}/partition-digest-pieces.pvtu" "${out}/partition-digest.json")
set_tests_properties(Pvbatch.PartitionOfPieces.1rank PROPERTIES
  FIXTURES_REQUIRED "partition_digest;partition_pieces")
paraadapt_add_pvbatch_test(Pvbatch.InterfaceExtraction.1ranks TestInterfaceExtraction.py RANKS 1
  ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/interface-digest.json")
paraadapt_add_pvbatch_test(Pvbatch.InterfaceExtraction.2ranks TestInterfaceExtraction.py RANKS 2
  ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/interface-digest.json" --compare)
set_tests_properties(Pvbatch.InterfaceExtraction.1ranks PROPERTIES FIXTURES_SETUP interface_digest)
set_tests_properties(Pvbatch.InterfaceExtraction.2ranks PROPERTIES FIXTURES_REQUIRED interface_digest)
# The 2-rank metric must equal the 1-rank one, recorded by the first test.
paraadapt_add_pvbatch_test(Pvbatch.SolutionMetric.1ranks TestSolutionMetric.py
  RANKS 1 ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/solution-metric.npy")
paraadapt_add_pvbatch_test(Pvbatch.SolutionMetric.2ranks TestSolutionMetric.py
  RANKS 2 ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${out}/solution-metric.npy" --compare)
set_tests_properties(Pvbatch.SolutionMetric.1ranks PROPERTIES FIXTURES_SETUP solution_metric)
set_tests_properties(Pvbatch.SolutionMetric.2ranks PROPERTIES FIXTURES_REQUIRED solution_metric)
# A rank with points but no cells: it hung the others in a collective once.
paraadapt_add_pvbatch_test(Pvbatch.SolutionMetricPointsOnlyRank.2ranks
  TestSolutionMetricPointsOnlyRank.py RANKS 2 ARGS ${plugin})
set_tests_properties(Pvbatch.SolutionMetricPointsOnlyRank.2ranks PROPERTIES TIMEOUT 60)
# The array selections of filters made in a script before their input ran, and
# the README's pvbatch example as written.
paraadapt_add_pvbatch_test(Pvbatch.ScriptDefaults TestScriptDefaults.py
  RANKS 1 ARGS ${plugin} "${data}" "${PROJECT_SOURCE_DIR}/README.md")
paraadapt_add_pvbatch_test(Pvbatch.LargeVtuRoundTrip TestLargeVtuRoundTrip.py
  RANKS 1 ARGS ${plugin} "${out}/LargeVtu")
paraadapt_add_pvbatch_test(Pvbatch.QualityImage TestQualityImage.py
  XVFB RANKS 1
  ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb" "${data}/Baseline/TestQualityImage.png"
    "${out}/QualityImage")
# The seed paper's Figures 1 (levels 1-4 of a cube in 32 parts) and 2 (a slab in
# 16 parts by BFS, BFS with restart and Hilbert), compared with baseline images.
paraadapt_add_pvbatch_test(Pvbatch.PartitionLevelsImage TestPartitionImages.py
  XVFB RANKS 1
  ARGS ${plugin} levels "${data}/Baseline/TestPartitionLevels.png" "${out}/PartitionLevelsImage")
paraadapt_add_pvbatch_test(Pvbatch.PartitionMethodsImage TestPartitionImages.py
  XVFB RANKS 1
  ARGS ${plugin} methods "${data}/Baseline/TestPartitionMethods.png" "${out}/PartitionMethodsImage")
# A rank that holds no cells (the reader gives the whole mesh to rank 0): no hang.
paraadapt_add_pvbatch_test(Pvbatch.PartitionEmptyRank.2ranks TestPartitionEmptyRank.py
  RANKS 2 ARGS ${plugin} "${data}/pragmatic-cube-linear.meshb")
set_tests_properties(Pvbatch.PartitionEmptyRank.2ranks PROPERTIES TIMEOUT 120)
# The remesher in the plugin: two adaptations of the UGAWG cube (cube-linear
# scaled to complexity 1000) on 1 rank, and on 2 ranks with frozen interfaces.
foreach(ranks 1 2)
  paraadapt_add_pvbatch_test(Pvbatch.CavityRemesh.${ranks}ranks TestCavityRemesh.py
    RANKS ${ranks}
    ARGS ${plugin} "${data}/cube-linear-00.mesh" cube-linear 1000 90)
endforeach()
# Each part of a Mesh Partition remeshed on its own (2 threads), 1 and 2 ranks:
# the faces between parts and each part's volume kept, the union valid.
foreach(ranks 1 2)
  paraadapt_add_pvbatch_test(Pvbatch.RemeshEachPart.${ranks}ranks TestRemeshEachPart.py
    RANKS ${ranks} ARGS ${plugin} "${data}/cube-linear-00.mesh" 5)
endforeach()
# Scattered pieces: a shaken 4^3 cube's cells dealt to 2 ranks at random (one
# by one or in clusters), six seeds; CavityRemesh (and with Remesh Each Part
# on four random parts), then ParallelAdapt from the same pieces, must give a
# valid union that tiles the cube once. By hand, more seeds and larger cubes:
# 30 seeds of a 6^3 cube pass on 2 ranks; with the parts, 20 seeds of 5^3 on 2
# ranks and 10 of 4^3 on 3.
paraadapt_add_pvbatch_test(Pvbatch.RandomPieces.2ranks TestRandomPieces.py RANKS 2
  ARGS ${plugin} 6 4 "${out}/RandomPieces")
set_tests_properties(Pvbatch.RandomPieces.2ranks PROPERTIES TIMEOUT 300)
# The level loop streamed to a .pvtu: 1 rank x 2 threads records its per-level
# figures, 2 ranks x 1 thread must give the same. One adaptation of the 162-tet
# UGAWG cube to complexity 4000 (a one-shot refinement: 70 % unit edges is
# what the serial remesher gets from that start, see Documentation/Benchmarks.md).
paraadapt_add_pvbatch_test(Pvbatch.ParallelAdapt.1rank2threads TestParallelAdapt.py RANKS 1
  ARGS ${plugin} "${data}/cube-linear-00.mesh" cube-linear 4000 "${out}/ParallelAdapt1" 2 70
    "${out}/parallel-adapt-digest.json")
paraadapt_add_pvbatch_test(Pvbatch.ParallelAdapt.2ranks TestParallelAdapt.py RANKS 2
  ARGS ${plugin} "${data}/cube-linear-00.mesh" cube-linear 4000 "${out}/ParallelAdapt2" 1 70
    "${out}/parallel-adapt-digest.json" --compare)
set_tests_properties(Pvbatch.ParallelAdapt.1rank2threads PROPERTIES FIXTURES_SETUP parallel_adapt_digest)
set_tests_properties(Pvbatch.ParallelAdapt.2ranks PROPERTIES FIXTURES_REQUIRED parallel_adapt_digest)
# The same loop driven from a ParaView client: pvpython starts a 2-rank
# pvserver, connects, adapts on the server, checks the result, stops it.
find_program(PARAADAPT_PVPYTHON pvpython REQUIRED)
add_test(NAME Pvpython.ParallelAdaptOnPvserver
  COMMAND ${PARAADAPT_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/TestPvserverAdapt.py" ${plugin}
    "${data}/cube-linear-00.mesh" "${out}/PvserverAdapt" ${MPIEXEC_EXECUTABLE} ${mpi_extra})
set_tests_properties(Pvpython.ParallelAdaptOnPvserver PROPERTIES LABELS "pvbatch" TIMEOUT 300)
# A rank that dies mid-job: the job must end (non-zero, no .pvtu), not hang.
find_program(PARAADAPT_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Pvbatch.ParallelAdaptRankDies
  COMMAND ${PARAADAPT_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/TestRankDies.py"
    ${MPIEXEC_EXECUTABLE} ${mpi_extra} -- ${PARAADAPT_PVBATCH} ${plugin}
    "${data}/cube-linear-00.mesh" "${out}/RankDies")
set_tests_properties(Pvbatch.ParallelAdaptRankDies PROPERTIES LABELS "pvbatch" TIMEOUT 300)
# Threads need cores: pinned to one core (as Open MPI pins a 1- or 2-rank job's
# ranks by default), a 2-thread job must say that its threads will share it;
# on two cores it must not.
find_program(PARAADAPT_TASKSET taskset)
if(PARAADAPT_TASKSET)
  set(affinity_job ${PARAADAPT_PVBATCH} "${PROJECT_SOURCE_DIR}/scripts/paraadapt_main.py"
    --plugin ${plugin} --input "${data}/cube-linear-00.mesh" --metric cube-linear
    --complexity 2000 --threads 2 --overwrite --no-report)
  add_test(NAME Pvbatch.ParallelAdapt.ThreadsOnOneCoreWarn
    COMMAND ${PARAADAPT_TASKSET} -c 0 ${affinity_job} --output "${out}/affinity-one-core.pvtu")
  set_tests_properties(Pvbatch.ParallelAdapt.ThreadsOnOneCoreWarn PROPERTIES LABELS "pvbatch"
    TIMEOUT 300 PASS_REGULAR_EXPRESSION "may run on 1 core\\(s\\)")
  cmake_host_system_information(RESULT host_cores QUERY NUMBER_OF_LOGICAL_CORES)
  if(host_cores GREATER_EQUAL 2)
    add_test(NAME Pvbatch.ParallelAdapt.ThreadsOnTwoCoresQuiet
      COMMAND ${PARAADAPT_TASKSET} -c 0,1 ${affinity_job} --output "${out}/affinity-two-cores.pvtu")
    set_tests_properties(Pvbatch.ParallelAdapt.ThreadsOnTwoCoresQuiet PROPERTIES LABELS "pvbatch"
      TIMEOUT 300 FAIL_REGULAR_EXPRESSION "CPU affinity")
  endif()
endif()
# The partition benchmark script on 2 ranks at a tiny size, so that its
# documented command keeps working (Testing/Benchmarks/smoke.sh; no time is
# checked). Its scratch .pvtu goes under TMPDIR, here the test tree's.
add_test(NAME Bench.PartitionMpi.2ranks
  COMMAND "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/smoke.sh"
    "^\\| level 2, BFSRestart \\| [1-9][0-9]* \\| [0-9.]+ \\| [1-9][0-9]* \\|$"
    ${MPIEXEC_EXECUTABLE} ${mpi_extra} ${MPIEXEC_NUMPROC_FLAG} 2 ${PARAADAPT_PVBATCH}
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/bench_partition_mpi.py" ${plugin} 12 8 1)
file(MAKE_DIRECTORY "${out}/BenchPartitionMpi")
set_tests_properties(Bench.PartitionMpi.2ranks PROPERTIES LABELS "bench;pvbatch" TIMEOUT 300
  ENVIRONMENT "TMPDIR=${out}/BenchPartitionMpi")
