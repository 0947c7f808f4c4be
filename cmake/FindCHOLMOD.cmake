# Finds CHOLMOD from SuiteSparse (Debian's libsuitesparse-dev ships no CMake
# config) and defines the imported target SuiteSparse::CHOLMOD.
# CHOLMOD's supernodal factorisation calls BLAS/LAPACK; on Debian the
# libblas.so.3 alternative selects OpenBLAS when libopenblas-dev is installed.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)
find_library(CHOLMOD_AMD_LIBRARY amd)
find_library(CHOLMOD_CAMD_LIBRARY camd)
find_library(CHOLMOD_COLAMD_LIBRARY colamd)
find_library(CHOLMOD_CCOLAMD_LIBRARY ccolamd)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR SUITESPARSE_CONFIG_LIBRARY
                CHOLMOD_AMD_LIBRARY CHOLMOD_COLAMD_LIBRARY)

if(CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
  add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES
      "${CHOLMOD_AMD_LIBRARY};${CHOLMOD_CAMD_LIBRARY};${CHOLMOD_COLAMD_LIBRARY};${CHOLMOD_CCOLAMD_LIBRARY};${SUITESPARSE_CONFIG_LIBRARY};${LAPACK_LIBRARIES};${BLAS_LIBRARIES}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY
  CHOLMOD_AMD_LIBRARY CHOLMOD_CAMD_LIBRARY CHOLMOD_COLAMD_LIBRARY CHOLMOD_CCOLAMD_LIBRARY)
