# ROS 1 nodes (optional): built when Debian's ROS packages are found (./run installs them).
# Nothing outside ros/ depends on this folder.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(O4A_ROS QUIET IMPORTED_TARGET roscpp actionlib tf2_ros)
endif()
set(O4A_GENACTION /usr/lib/actionlib_msgs/genaction.py)
set(O4A_GENCPP /usr/lib/gencpp/gen_cpp.py)
set(O4A_ROS_SHARE /usr/share)
foreach(f ${O4A_GENACTION} ${O4A_GENCPP} ${O4A_ROS_SHARE}/gencpp/msg.h.template
          ${O4A_ROS_SHARE}/sensor_msgs/msg/Image.msg ${O4A_ROS_SHARE}/actionlib_msgs/msg/GoalID.msg)
  if(NOT EXISTS ${f})
    set(O4A_ROS_FOUND OFF)
    message(STATUS "o4a: ROS part skipped (no ${f})")
  endif()
endforeach()
find_program(O4A_ROS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT O4A_ROS_FOUND OR NOT O4A_ROS_PYTHON)
  message(STATUS "o4a: ROS 1 not found; the ros/ nodes are not built")
  set(O4A_WITH_ROS OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "o4a: ROS 1 found (roscpp ${O4A_ROS_roscpp_VERSION}); building the ros/ nodes")
set(O4A_WITH_ROS ON PARENT_SCOPE)

# The NavigateToImage action: genaction turns it into seven messages, gencpp into headers
# (what catkin's generate_messages does, without making o4a a catkin package).
set(action ${CMAKE_CURRENT_SOURCE_DIR}/action/NavigateToImage.action)
set(msg_dir ${CMAKE_CURRENT_BINARY_DIR}/msg)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/o4a_ros)
set(parts Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
set(headers)
foreach(p ${parts})
  list(APPEND headers ${gen_dir}/NavigateToImage${p}.h)
endforeach()
set(includes -Io4a_ros:${msg_dir})
foreach(pkg std_msgs sensor_msgs geometry_msgs actionlib_msgs)
  list(APPEND includes -I${pkg}:${O4A_ROS_SHARE}/${pkg}/msg)
endforeach()
set(gen_commands)
foreach(p ${parts})
  list(APPEND gen_commands COMMAND ${O4A_ROS_PYTHON} ${O4A_GENCPP} ${msg_dir}/NavigateToImage${p}.msg -p o4a_ros
       -o ${gen_dir} -e ${O4A_ROS_SHARE}/gencpp ${includes})
endforeach()
add_custom_command(
  OUTPUT ${headers}
  COMMAND ${O4A_ROS_PYTHON} ${O4A_GENACTION} ${action} -o ${msg_dir} ${gen_commands}
  DEPENDS ${action}
  COMMENT "Generating the NavigateToImage action's C++ messages"
  VERBATIM)
add_custom_target(o4a_ros_messages DEPENDS ${headers})

# The testable, master-free half: motion <-> twists, the sensor watchdog, conversions, the
# decision image.
add_library(o4a_ros STATIC src/motion.cc src/motion_discretisation.cc src/sensor_watchdog.cc src/conversions.cc
                           src/decision_image.cc)
add_dependencies(o4a_ros o4a_ros_messages)
target_include_directories(o4a_ros PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(o4a_ros PUBLIC o4a_navigator o4a_core PkgConfig::O4A_ROS PRIVATE o4a_opencv)

add_executable(o4a_sim_node src/sim_node.cc)
target_link_libraries(o4a_sim_node PRIVATE o4a_ros o4a_sim o4a_core)
target_compile_definitions(o4a_sim_node PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")

add_executable(o4a_navigator_node src/navigator_node.cc)
target_link_libraries(o4a_navigator_node PRIVATE o4a_ros o4a_navigator o4a_learn o4a_sim o4a_core)

# A command-line action client: send a goal, print the feedback, exit with the outcome.
add_executable(o4a_send_goal src/send_goal.cc)
target_link_libraries(o4a_send_goal PRIVATE o4a_ros o4a_core)

# The same sampled episodes through ROS and through the C++ API (bench/ros_parity.sh).
add_executable(o4a_ros_episodes src/episodes_client.cc)
target_link_libraries(o4a_ros_episodes PRIVATE o4a_ros o4a_navigator o4a_learn o4a_sim o4a_core)
target_compile_definitions(o4a_ros_episodes PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")

# A scripted driver (random exploration with the laser) for recording training data.
add_executable(o4a_wander_node src/wander_node.cc)
target_link_libraries(o4a_wander_node PRIVATE o4a_ros o4a_core)

# The same episode through the C++ API, the reference the integration test compares with.
add_executable(o4a_ros_reference src/reference_episode.cc)
target_link_libraries(o4a_ros_reference PRIVATE o4a_navigator o4a_learn o4a_sim o4a_core)
target_compile_definitions(o4a_ros_reference PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")

foreach(t o4a_ros o4a_sim_node o4a_navigator_node o4a_send_goal o4a_wander_node o4a_ros_episodes
         o4a_ros_reference)
  o4a_set_warnings(${t})
endforeach()

# Bags: `o4a import rosbag` and the sim node's recording. rosbag_storage's pkg-config file asks
# for pluginlib's, which Debian 12 ships as a ROS 2 package with CMake files only, so the
# library and the include folders its headers need are named here.
find_library(O4A_ROSBAG_STORAGE rosbag_storage)
find_path(O4A_ROSBAG_INCLUDE rosbag/bag.h)
set(O4A_ROSBAG_INCLUDES)
foreach(dir pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(EXISTS /usr/include/${dir})
    list(APPEND O4A_ROSBAG_INCLUDES /usr/include/${dir})
  endif()
endforeach()
pkg_check_modules(O4A_ROSBAG_DEPS QUIET IMPORTED_TARGET roslz4 console_bridge)
if(O4A_ROSBAG_STORAGE AND O4A_ROSBAG_INCLUDE AND O4A_ROSBAG_DEPS_FOUND)
  add_library(o4a_ros_bag STATIC src/bag_import.cc)
  target_include_directories(o4a_ros_bag SYSTEM PUBLIC ${O4A_ROSBAG_INCLUDES})
  target_link_libraries(o4a_ros_bag PUBLIC o4a_ros o4a_core ${O4A_ROSBAG_STORAGE} PkgConfig::O4A_ROSBAG_DEPS
                                           boost_filesystem)
  o4a_set_warnings(o4a_ros_bag)
  target_link_libraries(o4a_sim_node PRIVATE o4a_ros_bag)
  target_compile_definitions(o4a_sim_node PRIVATE O4A_WITH_ROSBAG)
else()
  message(STATUS "o4a: rosbag_storage not found; `o4a import rosbag` and bag recording are not built")
endif()

# roslaunch finds the nodes through this package.xml beside them (ROS_PACKAGE_PATH=<build>/ros).
configure_file(package.xml ${CMAKE_CURRENT_BINARY_DIR}/package.xml COPYONLY)
