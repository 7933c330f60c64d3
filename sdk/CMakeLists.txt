# poise_sdk: the C++ core (rig, motion, formulation, solver, validation). Eigen only in its
# public headers; Ipopt and Bullet stay inside their own source folders.
add_library(poise_sdk STATIC
  src/rig/anthropometry.cpp
  src/rig/rig_builder.cpp
  src/rig/shape_inertia.cpp
  src/motion/link_trajectory.cpp
  src/motion/forward_kinematics.cpp
  src/motion/source_clip.cpp
  src/report/json_writer.cpp
  src/report/report.cpp
)
target_include_directories(poise_sdk
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poise_sdk PUBLIC Eigen3::Eigen)
