# The VTK-free mesh kernel: plain C++17, CGAL for exact predicates only.
file(GLOB kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
file(GLOB kernel_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(ParaAdaptKernel ${kernel_sources} ${kernel_headers})
target_include_directories(ParaAdaptKernel PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ParaAdaptKernel PRIVATE CGAL::CGAL)
target_compile_options(ParaAdaptKernel PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
# The remesher's hot loops call across files (RemeshState -> Metric ->
# Predicates): link-time optimisation inlines them, and, in a shared library,
# -fno-semantic-interposition lets calls within a file inline too. Together
# 7.7 % fewer instructions on a cube-linear adaptation (callgrind), the same
# meshes.
include(CheckIPOSupported)
check_ipo_supported(RESULT paraadapt_ipo LANGUAGES CXX)
if(paraadapt_ipo)
  set_property(TARGET ParaAdaptKernel PROPERTY INTERPROCEDURAL_OPTIMIZATION_RELEASE TRUE)
  set_property(TARGET ParaAdaptKernel PROPERTY INTERPROCEDURAL_OPTIMIZATION_RELWITHDEBINFO TRUE)
endif()
target_compile_options(ParaAdaptKernel PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
