# Every third-party dependency is found here, once, as DESIGN.md prescribes.
# First what the file readers need (core, sim, the bundle and options of learn): the fuzz build
# (O4A_FUZZ) stops there, so it needs neither torch nor the solvers.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(EXPAT REQUIRED)  # GraphML reading
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the bundle manifest

add_library(o4a_hdf5 INTERFACE)
target_include_directories(o4a_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(o4a_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(o4a_hdf5 INTERFACE ${HDF5_DEFINITIONS})

add_library(o4a_opencv INTERFACE)
target_include_directories(o4a_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(o4a_opencv INTERFACE ${OpenCV_LIBS})

if(O4A_FUZZ)
  return()
endif()

# libceres-dev pulls in ATLAS, and Debian's Ceres names ATLAS's libf77blas and libatlas in its link
# interface (its SuiteSparse targets too, through FindBLAS). Linked into a binary, libf77blas's sgemm_
# wins over the system libblas and every torch matmul runs on ATLAS's generic kernels (graph build
# measured 2.6x slower). Ceres needs only the standard BLAS/LAPACK symbols: the generic libblas and
# liblapack, which Debian's alternatives point at OpenBLAS.
set(BLA_VENDOR Generic)
find_package(Ceres REQUIRED)
get_target_property(_o4a_ceres_libs Ceres::ceres INTERFACE_LINK_LIBRARIES)
list(FILTER _o4a_ceres_libs EXCLUDE REGEX "lib(f77blas|atlas)\\.so")
set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${_o4a_ceres_libs}")
# CGAL's Eigen support needs Eigen3 found first.
find_package(CGAL REQUIRED)
include(CGAL_Eigen3_support)
# A plain find_package(NLopt) finds the C library; the C++ one lives in nlopt_cxx.
find_package(NLopt CONFIG REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
# Torch: Debian's CPU build by default; point Torch_DIR at an official (CUDA) libtorch to use a GPU.
find_package(Torch REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nanoflann REQUIRED)

# Header-only libraries without CMake configs.
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)
find_path(GUDHI_INCLUDE_DIR gudhi/Simplex_tree.h REQUIRED)

add_library(o4a_spectra INTERFACE)
target_include_directories(o4a_spectra SYSTEM INTERFACE ${SPECTRA_INCLUDE_DIR})
target_link_libraries(o4a_spectra INTERFACE Eigen3::Eigen)

add_library(o4a_gudhi INTERFACE)
target_include_directories(o4a_gudhi SYSTEM INTERFACE ${GUDHI_INCLUDE_DIR})

# Torch's targets are un-namespaced (torch, c10, …): ours are all prefixed o4a_.
add_library(o4a_torch INTERFACE)
target_link_libraries(o4a_torch INTERFACE ${TORCH_LIBRARIES})
target_include_directories(o4a_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
