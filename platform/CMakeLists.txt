# platform/: per-robot and per-board code, configuration loading, and the wiring that
# assembles tasks into the executable. May use every room above it.
file(GLOB_RECURSE TALUS_PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER TALUS_PLATFORM_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(talus_platform STATIC ${TALUS_PLATFORM_SOURCES})
# libpng writes the simulated runs' map.png (platform/sim/world/png_file.cpp).
find_package(PNG REQUIRED)
# urdfdom reads robot descriptions (platform/robot/robot_model.cpp); tinyxml, the XML
# parser urdfdom is built on, gives line numbers for its errors (urdf_attribute_check.cpp).
find_package(urdfdom REQUIRED)
find_library(TALUS_TINYXML tinyxml REQUIRED)
target_include_directories(talus_platform SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(talus_platform PUBLIC talus_rt talus_drivers talus_nav yaml-cpp
                      PRIVATE PNG::PNG ${urdfdom_LIBRARIES} ${TALUS_TINYXML})
target_compile_definitions(talus_platform PUBLIC
  TALUS_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "TALUS_VERSION=\"${PROJECT_VERSION}\"")
# The build id is regenerated at every build (see cmake/build_id.cmake).
set(TALUS_BUILD_ID_SOURCE ${PROJECT_BINARY_DIR}/generated/build_id.cpp)
add_custom_target(talus_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${TALUS_BUILD_ID_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_id.cmake
  BYPRODUCTS ${TALUS_BUILD_ID_SOURCE}
  COMMENT "build id")
target_sources(talus_platform PRIVATE ${TALUS_BUILD_ID_SOURCE})
add_dependencies(talus_platform talus_build_id)

add_executable(talus main.cpp)
target_link_libraries(talus PRIVATE talus_platform ${TALUS_MALLOC_INTERPOSER})
set_target_properties(talus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
