# Google Benchmark programs: run by hand (see Documentation/Benchmarks.md), not in ctest.
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Bench*.cxx")
# Drivers with their own main(), printing tables instead of Google Benchmark output.
set(plain_drivers BenchExtractParts BenchLevelAdapt BenchPartition BenchRemesh BenchRemeshVsMmg)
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
