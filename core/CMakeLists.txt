# Shared numerical routines (quadrature, root finding, least squares) used by plugins.
file(GLOB TYRELAB_NUMERICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/numerics/*.cpp)
add_library(tyrelab_core SHARED
  src/Analysis.cpp
  src/Component.cpp
  src/ConfigNode.cpp
  src/Csv.cpp
  src/Errors.cpp
  src/Format.cpp
  src/fe/CellTopology.cpp
  src/fe/Contact.cpp
  src/fe/ElementAssembly.cpp
  src/fe/ElementFormulation.cpp
  src/fe/ElementOutput.cpp
  src/fe/PressureStiffness.cpp
  src/fe/LoadCurve.cpp
  src/fe/Mesh.cpp
  src/fe/MeshSource.cpp
  src/Log.cpp
  src/Material.cpp
  src/Parameters.cpp
  src/Plot.cpp
  src/PluginHost.cpp
  src/Registrar.cpp
  src/Registry.cpp
  src/EngineRun.cpp
  src/Study.cpp
  src/Sweep.cpp
  src/Version.cpp
  src/VtkXml.cpp
  ${TYRELAB_NUMERICS_SOURCES}
)
add_library(tyrelab::core ALIAS tyrelab_core)
set_target_properties(tyrelab_core PROPERTIES EXPORT_NAME core VERSION ${PROJECT_VERSION}
                                              SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tyrelab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# BOOST_DLL_USE_STD_FS: without it Boost.System's inline statics become unique symbols and
# dlclose silently keeps plugins mapped (engineering-notes.md).
target_compile_definitions(tyrelab_core
  PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE TYRELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(tyrelab_core PUBLIC Boost::headers Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                                   PRIVATE ${CMAKE_DL_LIBS})

install(TARGETS tyrelab_core EXPORT tyrelabTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tyrelab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
