# Finds SuiteSparse's CHOLMOD (Debian's libsuitesparse-dev 5.12 ships no CMake
# configuration) and the BLAS it should run on: OpenBLAS (libopenblas-dev),
# about four times faster than the reference BLAS at factoring the insert
# layer's stiffness (issue 40's probe: 19.6 s -> 4.7 s, 141k dof).
#
# Defines the imported target CHOLMOD::CHOLMOD (headers, libcholmod and the
# SuiteSparse libraries it needs, OpenBLAS linked first so CHOLMOD's BLAS
# calls resolve to it) and CHOLMOD_FOUND.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
foreach(part amd colamd camd ccolamd)
  string(TOUPPER ${part} PART)
  find_library(${PART}_LIBRARY ${part})
endforeach()
find_library(OPENBLAS_LIBRARY openblas)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR SUITESPARSECONFIG_LIBRARY
                                  AMD_LIBRARY COLAMD_LIBRARY CAMD_LIBRARY CCOLAMD_LIBRARY OPENBLAS_LIBRARY)
if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD INTERFACE IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OPENBLAS_LIBRARY};${CHOLMOD_LIBRARY};${AMD_LIBRARY};${COLAMD_LIBRARY};${CAMD_LIBRARY};${CCOLAMD_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSECONFIG_LIBRARY AMD_LIBRARY COLAMD_LIBRARY CAMD_LIBRARY
                 CCOLAMD_LIBRARY OPENBLAS_LIBRARY)
