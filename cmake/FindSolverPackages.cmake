# Imported targets for the Debian 12 solver packages that ship no usable CMake files:
#   SuiteSparse 5.12 (libsuitesparse-dev: no CMake or pkg-config files, headers under
#   include/suitesparse) -> SuiteSparse::cholmod, SuiteSparse::umfpack
#   SUNDIALS 6.4 (libsundials-dev: its SUNDIALSConfig.cmake looks for MPI, PETSc and hypre,
#   which KINSOL on serial vectors does not need) -> SUNDIALS::kinsol (with nvecserial)
# Both are linked PRIVATE by tyrelab_sparse only (docs/solvers.md), so the installed package
# and third-party plugins never need to find them. The targets are GLOBAL: the tests link
# CHOLMOD directly too (an independent shift-invert operator for the Spectra cross-check).
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
foreach(lib cholmod umfpack suitesparseconfig)
  find_library(SuiteSparse_${lib}_LIBRARY ${lib})
endforeach()
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS SuiteSparse_INCLUDE_DIR
  SuiteSparse_cholmod_LIBRARY SuiteSparse_umfpack_LIBRARY
  SuiteSparse_suitesparseconfig_LIBRARY)

find_path(SUNDIALS_INCLUDE_DIR kinsol/kinsol.h)
find_library(SUNDIALS_kinsol_LIBRARY sundials_kinsol)
find_library(SUNDIALS_nvecserial_LIBRARY sundials_nvecserial)
find_package_handle_standard_args(KINSOL REQUIRED_VARS SUNDIALS_INCLUDE_DIR
  SUNDIALS_kinsol_LIBRARY SUNDIALS_nvecserial_LIBRARY)

function(tyrelab_imported_library target library include_dir)
  if(NOT TARGET ${target})
    add_library(${target} UNKNOWN IMPORTED GLOBAL)
    set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${library}"
                                               INTERFACE_INCLUDE_DIRECTORIES "${include_dir}")
    if(ARGN)
      set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${ARGN}")
    endif()
  endif()
endfunction()

if(SuiteSparse_FOUND)
  tyrelab_imported_library(SuiteSparse::config "${SuiteSparse_suitesparseconfig_LIBRARY}"
                           "${SuiteSparse_INCLUDE_DIR}")
  tyrelab_imported_library(SuiteSparse::cholmod "${SuiteSparse_cholmod_LIBRARY}"
                           "${SuiteSparse_INCLUDE_DIR}" SuiteSparse::config)
  tyrelab_imported_library(SuiteSparse::umfpack "${SuiteSparse_umfpack_LIBRARY}"
                           "${SuiteSparse_INCLUDE_DIR}" "SuiteSparse::cholmod;SuiteSparse::config")
endif()
if(KINSOL_FOUND)
  tyrelab_imported_library(SUNDIALS::nvecserial "${SUNDIALS_nvecserial_LIBRARY}" "${SUNDIALS_INCLUDE_DIR}")
  tyrelab_imported_library(SUNDIALS::kinsol "${SUNDIALS_kinsol_LIBRARY}" "${SUNDIALS_INCLUDE_DIR}"
                           SUNDIALS::nvecserial)
endif()
