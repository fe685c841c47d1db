# One library, capsize::capsize. Every module under src/<module>/ adds its .cpp files here by
# the glob, so a new module needs no edit of this file; public headers live in include/capsize/.
file(GLOB_RECURSE CAPSIZE_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The PETSc-based solver lives in src/cfd/petsc/; only it needs PETSc and MPI (the case schema in
# src/cfd/ does not, so `capsize validate` and docs/schema.md are the same in every build).
if(NOT CAPSIZE_WITH_CFD)
  list(FILTER CAPSIZE_LIB_SOURCES EXCLUDE REGEX "/cfd/petsc/")
endif()
add_library(capsize_lib ${CAPSIZE_LIB_SOURCES})
add_library(capsize::capsize ALIAS capsize_lib)
set_target_properties(capsize_lib PROPERTIES OUTPUT_NAME capsize EXPORT_NAME capsize
                                             POSITION_INDEPENDENT_CODE ON)
target_include_directories(capsize_lib
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Private dependencies through pkg-config: FFTW (analysis/harmonics), cairo (plot/) and
# fontconfig (only to free its caches at exit). No public header includes them, but a static
# capsize still makes users link them, so capsizeConfig.cmake finds them again.
pkg_check_modules(CAPSIZE_PRIVATE_DEPS REQUIRED IMPORTED_TARGET fftw3 cairo fontconfig)
target_link_libraries(capsize_lib PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
                                  PRIVATE Boost::headers PkgConfig::CAPSIZE_PRIVATE_DEPS)
target_compile_definitions(capsize_lib PRIVATE CAPSIZE_VERSION="${PROJECT_VERSION}")
target_compile_features(capsize_lib PUBLIC cxx_std_20)
capsize_set_warnings(capsize_lib)
# Unity batches: most of a translation unit's time is spent in the same headers (Eigen, fmt,
# nlohmann-json, yaml-cpp), so compiling 8 sources at once halves the library's CPU time on a
# clean build (measured: docs/architecture.md, "Build time"). Sources therefore must not share
# names in anonymous namespaces within a module. The CFD sources stay separate: the PETSc
# solver files are large on their own and each keeps its own PETSc error-check helper.
# -DCAPSIZE_UNITY_BUILD=OFF for quicker incremental builds while editing the library.
if(CAPSIZE_UNITY_BUILD)
  set_target_properties(capsize_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  set(capsize_cfd_sources ${CAPSIZE_LIB_SOURCES})
  list(FILTER capsize_cfd_sources INCLUDE REGEX "/src/cfd/")
  set_source_files_properties(${capsize_cfd_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

if(CAPSIZE_WITH_CFD)
  # PETSc and MPI by their library paths (not pkg-config's imported target): the installed package
  # config then needs no PETSc lookup, and PETSc's own -D_FORTIFY_SOURCE flags stay out of our
  # debug build. Their headers are SYSTEM and private: no public capsize header includes them.
  find_library(CAPSIZE_PETSC_LIBRARY NAMES ${PETSC_LIBRARIES} HINTS ${PETSC_LIBRARY_DIRS} REQUIRED)
  target_include_directories(capsize_lib SYSTEM PRIVATE ${PETSC_INCLUDE_DIRS} ${MPI_CXX_INCLUDE_DIRS})
  target_link_libraries(capsize_lib PRIVATE ${CAPSIZE_PETSC_LIBRARY} ${MPI_CXX_LIBRARIES})
  target_compile_definitions(capsize_lib PUBLIC CAPSIZE_HAS_CFD=1)
endif()
