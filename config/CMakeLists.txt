# The modules' config structs are plain header-only data (furrow/<module>/config.hpp); config/
# needs their headers, not their libraries.
add_library(furrow_apps_config INTERFACE)
target_include_directories(furrow_apps_config INTERFACE ${PROJECT_SOURCE_DIR}/apps/include
                                                        ${PROJECT_SOURCE_DIR}/frontend/include
                                                        ${PROJECT_SOURCE_DIR}/loop/include
                                                        ${PROJECT_SOURCE_DIR}/backend/include)

if(TARGET yaml-cpp::yaml-cpp)
  set(FURROW_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(FURROW_YAML_TARGET yaml-cpp)
endif()

furrow_library(furrow_config
  SOURCES src/config.cpp src/tables.cpp src/field_table.cpp src/camera_files.cpp src/yaml_util.cpp
  PUBLIC_DEPS furrow_core furrow_apps_config
  PRIVATE_DEPS ${FURROW_YAML_TARGET})
