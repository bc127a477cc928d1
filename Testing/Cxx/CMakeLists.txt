# GoogleTest of the VTK filters (serial); MPI behaviour is tested by the pvbatch tests.
add_executable(TestParaAdaptFilters TestFilterBadInput.cxx TestFilterConformity.cxx TestFilterConverter.cxx
  FilterTestUtilities.cxx
  TestFilterPartitionBadInput.cxx TestFilterRemesh.cxx)
target_link_libraries(TestParaAdaptFilters PRIVATE
  ParaAdapt::FiltersCore ParaAdaptKernel GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
target_compile_definitions(TestParaAdaptFilters PRIVATE
  PARAADAPT_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  PARAADAPT_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
include(GoogleTest)
gtest_discover_tests(TestParaAdaptFilters TEST_PREFIX "Filters." PROPERTIES LABELS filters
  DISCOVERY_TIMEOUT 60)
