# poise_sdk: the C++ core (rig, motion, formulation, solver, validation). Eigen only in its
# public headers; Ipopt and Bullet stay inside their own source folders.
add_library(poise_sdk STATIC
  src/rig/anthropometry.cpp
  src/rig/rig_builder.cpp
  src/rig/shape_inertia.cpp
  src/motion/link_trajectory.cpp
  src/motion/forward_kinematics.cpp
  src/motion/source_clip.cpp
  src/motion/cyclic_offset.cpp
  src/util/nnls.cpp
  src/util/output_file.cpp
  src/validation/residual_check.cpp
  src/validation/hand_of_god.cpp
  src/validation/deviation.cpp
  src/validation/bullet_ragdoll.cpp
  src/validation/ragdoll_playback.cpp
  src/validation/balance_layer.cpp
  src/validation/contact_distribution.cpp
  src/validation/foot_metrics.cpp
  src/util/json_writer.cpp
  src/util/json_value.cpp
  src/report/report_reader.cpp
  src/report/report.cpp
  src/report/html_report.cpp
  src/report/base64.cpp
  src/motion/cyclic_offset_fit.cpp
  src/motion/in_place_detection.cpp
  src/nlp/problem.cpp
  src/formulation/problem_layout.cpp
  src/formulation/problem_data.cpp
  src/formulation/variables.cpp
  src/formulation/kinematic_rows.cpp
  src/formulation/dynamics_rows.cpp
  src/formulation/contact_rows.cpp
  src/formulation/heading_frames.cpp
  src/formulation/objective.cpp
  src/formulation/tracking_objective.cpp
  src/formulation/editing_objective.cpp
  src/formulation/synthesis_terms.cpp
  src/formulation/cleanup_problem.cpp
  src/formulation/scaling.cpp
  src/solver/ipopt_adapter.cpp
  src/solver/mumps_counting.cpp
  src/solver/cleanup.cpp
  src/solver/coarse_to_fine.cpp
  src/editing/edit_parameters.cpp
  src/editing/time_warp.cpp
  src/editing/bend_cycle.cpp
  src/editing/edit_cycle.cpp
  src/editing/transition.cpp
  src/solver/blas_kernel.cpp
  src/solver/solve_status.cpp
  src/solver/solve_settings.cpp
  src/pipeline/time_range.cpp
  src/pipeline/run_checks.cpp
  src/pipeline/run_report.cpp
  src/pipeline/clean_job.cpp
  src/pipeline/edit_job.cpp
  src/pipeline/transition_job.cpp
  src/pipeline/validate_job.cpp
  src/pipeline/report_job.cpp
  src/pipeline/window_plan.cpp
  src/pipeline/window_solve.cpp
  src/pipeline/window_join.cpp
)
target_include_directories(poise_sdk
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poise_sdk PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT PkgConfig::BULLET ${CMAKE_DL_LIBS})
# The solver adapter interposes MUMPS's dmumps_c to count factorizations
# (src/solver/mumps_counting.hpp): whatever links the SDK exports it so that Ipopt binds to it.
target_link_options(poise_sdk INTERFACE -Wl,--export-dynamic-symbol=dmumps_c)
include(${CMAKE_CURRENT_SOURCE_DIR}/report_viewer.cmake)
