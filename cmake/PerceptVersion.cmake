# percept --version prints the project version and the git hash of the tree it was built from.
# The hash is refreshed on every build (write-if-changed, so nothing relinks when it is the same).
set(PERCEPT_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/percept_version.cpp)
add_custom_target(percept_version_stamp ALL
  BYPRODUCTS ${PERCEPT_VERSION_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${PERCEPT_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_LIST_DIR}/WriteVersion.cmake
  COMMENT "Stamping the git hash")
