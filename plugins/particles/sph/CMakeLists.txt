# SPH (docs/sph.md): the method as a library (also linked by the tests and the benchmark) and
# the plugin "sph" with the analysis sph.dynamics around it.
add_library(tyrelab_sph_lib STATIC
  Kernel.cpp Region.cpp NeighbourList.cpp SupportList.cpp SymmetryPlanes.cpp RigidShape.cpp RigidMotion.cpp ContactSurface.cpp SphModel.cpp
  SphSolver.cpp PairSchedule.cpp PairRecords.cpp PairPasses.cpp ParticleSeries.cpp SphAnalysis.cpp)
set_target_properties(tyrelab_sph_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tyrelab_sph_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tyrelab_sph_lib PUBLIC tyrelab_core)

tyrelab_add_plugin(sph SOURCES SphPlugin.cpp LIBRARIES tyrelab_sph_lib)
# The pair loops need sqrt without errno to vectorise (PairPasses.cpp: multi-versioned loops).
set_source_files_properties(PairPasses.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;--param=vect-max-peeling-for-alignment=0;-mtune-ctrl=use_gather")
