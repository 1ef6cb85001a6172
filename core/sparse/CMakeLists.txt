# tyrelab_sparse: sparse assembly, direct factorisations, the generalised eigensolver and the
# Newton solver that the implicit and modal analyses (plugins) build on.
#
# A library of its own rather than part of tyrelab_core: only the analyses that solve sparse
# systems need it, and its solver back ends (CHOLMOD and UMFPACK from SuiteSparse, KINSOL from
# SUNDIALS, docs/solvers.md "Back ends") must not become dependencies of every plugin and of
# the host. It is a shared library so that the plugins that link it share one copy; its back
# ends stay behind pimpl classes, so its public headers need only Eigen and the core, and a
# third party links tyrelab::sparse without finding any solver package.
include(${PROJECT_SOURCE_DIR}/cmake/FindSolverPackages.cmake)
if(NOT SuiteSparse_FOUND OR NOT KINSOL_FOUND)
  message(FATAL_ERROR "tyrelab_sparse needs SuiteSparse (CHOLMOD, UMFPACK) and SUNDIALS KINSOL: "
                      "scripts/tyrelab-dev.sh deps installs libsuitesparse-dev and libsundials-dev")
endif()
file(GLOB TYRELAB_SPARSE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tyrelab_sparse SHARED ${TYRELAB_SPARSE_SOURCES})
add_library(tyrelab::sparse ALIAS tyrelab_sparse)
set_target_properties(tyrelab_sparse PROPERTIES EXPORT_NAME sparse VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tyrelab_sparse PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tyrelab_sparse PUBLIC tyrelab_core Eigen3::Eigen)
target_link_libraries(tyrelab_sparse PRIVATE SuiteSparse::cholmod SuiteSparse::umfpack
                                             SUNDIALS::kinsol)
# Plugins load it through their $ORIGIN/../.. rpath (lib/); it finds tyrelab_core beside it.
set_target_properties(tyrelab_sparse PROPERTIES INSTALL_RPATH "$ORIGIN")

install(TARGETS tyrelab_sparse EXPORT tyrelabTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tyrelab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
