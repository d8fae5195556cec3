# ROS1 bag support (datasets/src/bag/): Debian 12's rosbag_storage and the message headers.
# Sets FURROW_HAVE_ROSBAG and, when ON, the interface target furrow_rosbag_deps.
# Packages: librosbag-storage-dev libroslz4-dev libsensor-msgs-dev libgeometry-msgs-dev
# libnav-msgs-dev libbz2-dev (./furrow.sh installs them). -DFURROW_WITH_ROSBAG=OFF builds without.
option(FURROW_WITH_ROSBAG "Read ROS1 bags (needs Debian's rosbag_storage packages)" ON)
set(FURROW_HAVE_ROSBAG OFF)
if(FURROW_WITH_ROSBAG)
  # rosbag_storageConfig.cmake loads pluginlib, whose ament_cmake_core runs a Python script that
  # imports ament_package (python3-ament-package, installed for Debian's /usr/bin/python3). A
  # pyenv or venv python3 first in PATH makes that a FATAL_ERROR even with QUIET, so choose a
  # python3 that has the module before asking for the package.
  set(_furrow_ros_python "")
  foreach(_py ${Python3_EXECUTABLE} python3 /usr/bin/python3)
    find_program(_furrow_py NAMES ${_py} NO_CACHE)
    if(_furrow_py)
      execute_process(COMMAND ${_furrow_py} -c "import ament_package"
                      RESULT_VARIABLE _furrow_rc OUTPUT_QUIET ERROR_QUIET)
      if(_furrow_rc EQUAL 0)
        set(_furrow_ros_python ${_furrow_py})
        unset(_furrow_py)
        break()
      endif()
    endif()
    unset(_furrow_py)
  endforeach()
  if(_furrow_ros_python)
    set(Python3_EXECUTABLE ${_furrow_ros_python} CACHE FILEPATH "python3 with ament_package" FORCE)
    # ament would add 'uninstall' targets; the catkin configs define no imported targets.
    set(AMENT_CMAKE_UNINSTALL_TARGET OFF CACHE BOOL "no ament uninstall target" FORCE)
    find_package(BZip2 QUIET)
    find_package(rosbag_storage CONFIG QUIET)
    find_package(sensor_msgs CONFIG QUIET)
    # Message packages are header-only; find_package(nav_msgs) needs genmsg, which Debian lacks.
    find_path(FURROW_NAV_MSGS_INCLUDE nav_msgs/Odometry.h)
    find_path(FURROW_GEOMETRY_MSGS_INCLUDE geometry_msgs/PoseStamped.h)
    find_path(FURROW_ROSLZ4_INCLUDE roslz4/lz4s.h)
    if(rosbag_storage_FOUND AND sensor_msgs_FOUND AND BZip2_FOUND AND FURROW_NAV_MSGS_INCLUDE
       AND FURROW_GEOMETRY_MSGS_INCLUDE AND FURROW_ROSLZ4_INCLUDE)
      add_library(furrow_rosbag_deps INTERFACE)
      target_include_directories(furrow_rosbag_deps SYSTEM INTERFACE
        ${rosbag_storage_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS} ${FURROW_NAV_MSGS_INCLUDE}
        ${FURROW_GEOMETRY_MSGS_INCLUDE} ${FURROW_ROSLZ4_INCLUDE})
      # rosbag_storage's list lacks rostime and roscpp_serialization: sensor_msgs' has them.
      target_link_libraries(furrow_rosbag_deps INTERFACE
        ${rosbag_storage_LIBRARIES} ${sensor_msgs_LIBRARIES} BZip2::BZip2)
      set(FURROW_HAVE_ROSBAG ON)
    endif()
  endif()
  if(NOT FURROW_HAVE_ROSBAG)
    message(STATUS "ROS1 bag support: OFF (install librosbag-storage-dev libroslz4-dev "
                   "libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libbz2-dev, or run "
                   "./furrow.sh build, then configure again)")
  endif()
endif()
if(FURROW_HAVE_ROSBAG)
  message(STATUS "ROS1 bag support: ON")
endif()
