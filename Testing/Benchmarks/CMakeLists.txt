# Google Benchmark programs and table drivers: measured by hand (see
# Documentation/Benchmarks.md); ctest only runs the drivers at tiny sizes (below).
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Bench*.cxx")
# Drivers with their own main(), printing tables instead of Google Benchmark output.
set(plain_drivers BenchExtractParts BenchLevelAdapt BenchPartition BenchRemesh BenchRemeshParts
  BenchRemeshVsMmg BenchWorstTets)
foreach(bench_source IN LISTS benchmark_sources)
  get_filename_component(bench_name "${bench_source}" NAME_WE)
  add_executable(${bench_name} "${bench_source}")
  if(bench_name IN_LIST plain_drivers)
    target_link_libraries(${bench_name} PRIVATE ParaAdaptKernel)
  else()
    target_link_libraries(${bench_name} PRIVATE ParaAdaptKernel benchmark::benchmark_main)
  endif()
endforeach()

# METIS (Debian: libmetis-dev) is an optional yardstick for BenchPartition only;
# the kernel never links it.
find_path(PARAADAPT_METIS_INCLUDE_DIR metis.h)
find_library(PARAADAPT_METIS_LIBRARY metis)
if(TARGET BenchPartition AND PARAADAPT_METIS_INCLUDE_DIR AND PARAADAPT_METIS_LIBRARY)
  message(STATUS "BenchPartition: comparing with METIS (${PARAADAPT_METIS_LIBRARY})")
  target_include_directories(BenchPartition PRIVATE "${PARAADAPT_METIS_INCLUDE_DIR}")
  target_link_libraries(BenchPartition PRIVATE "${PARAADAPT_METIS_LIBRARY}")
  target_compile_definitions(BenchPartition PRIVATE PARAADAPT_HAVE_METIS=1)
endif()

# Smoke runs of the table drivers at tiny sizes (label "bench"): each must
# exit 0 and print its last line (and valid meshes), so that the commands of
# Documentation/Benchmarks.md keep working. No time is checked.
set(bench_smoke "${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh")
set(bench_mesh "${PROJECT_SOURCE_DIR}/Data/cube-linear-00.mesh")
function(paraadapt_add_bench_smoke name regex)
  add_test(NAME Bench.${name} COMMAND ${bench_smoke} "${regex}" ${ARGN})
  set_tests_properties(Bench.${name} PROPERTIES LABELS "bench" TIMEOUT 120)
endfunction()
paraadapt_add_bench_smoke(Partition "^Piece steps: cube n = 10 " $<TARGET_FILE:BenchPartition>
  --n=10 --parts=8 --runs=1 --metis-runs=1 --aniso-n=8 --aniso-parts=4 --shrink-n=10
  --shrink-parts=8 --steps-n=10)
paraadapt_add_bench_smoke(Remesh
  "^validity: 0 non-positive tets, 0 faces of more than two tets, 0 uncovered boundary faces, 0 overlapping face pairs, 0 orphan surface triangles$"
  $<TARGET_FILE:BenchRemesh> cube-linear ${bench_mesh} 1)
paraadapt_add_bench_smoke(RemeshVsMmg "^ParaAdapt +1 .* valid$" $<TARGET_FILE:BenchRemeshVsMmg>
  cube-linear 0 ${bench_mesh} 1 "${CMAKE_CURRENT_BINARY_DIR}/remesh-vs-mmg-smoke")
paraadapt_add_bench_smoke(LevelAdapt "^levels +[0-9]+ .* valid$" $<TARGET_FILE:BenchLevelAdapt>
  polar-2 2000 ${bench_mesh} 1 4 1 1000 1)
paraadapt_add_bench_smoke(RemeshParts "^parts, 2t +[0-9]+ .* valid$"
  $<TARGET_FILE:BenchRemeshParts> polar-2 2000 ${bench_mesh} 1 4 1,2 1)
# The loop's spread (remesh_spread.sh through level_adapt_case.sh), tiny.
paraadapt_add_bench_smoke(LevelSpread "^[0-9]+ of 5 settings meet the goals$" env
  LEVEL_BENCH=$<TARGET_FILE:BenchLevelAdapt> LEVEL_COMPLEXITY=2000 LEVEL_PARTS=4
  LEVEL_MIN_TETS=1000 ${CMAKE_CURRENT_SOURCE_DIR}/remesh_spread.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/level_adapt_case.sh polar-2 ${bench_mesh} 1)
# The random-case survey over the kernel test's 16 seeds (the test target is
# there whenever the kernel tests are).
if(TARGET KernelTestRemesherRandomCases)
  paraadapt_add_bench_smoke(RandomCaseSurvey "^all +16 +[0-9.]+ +[0-9.]+ +[0-9.]+ "
    ${CMAKE_CURRENT_SOURCE_DIR}/random_case_survey.sh $<TARGET_FILE:KernelTestRemesherRandomCases>
    0 16)
endif()
paraadapt_add_bench_smoke(ExtractParts "^\\| 1024 \\| .* \\| yes \\|$" $<TARGET_FILE:BenchExtractParts> 12 1)
paraadapt_add_bench_smoke(WorstTets "^  edge lengths: 0-1 " $<TARGET_FILE:BenchWorstTets>
  cube-linear ${bench_mesh} 2)
