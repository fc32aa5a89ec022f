# Spacecraft model (docs/design.md §5, §9): environment torques, rigid-body dynamics and RK4, attitude controller,
# PWM thrusters and the actuator simulator's core. Plain domain library: no DDS, no files, no clock.
# The torque and dynamics headers are templates on the scalar so the OPM/TCOPM planners can differentiate
# them with Eigen's AutoDiffScalar.
add_library(gnc_spacecraft STATIC
  spacecraft_model.cpp
  orbit_sampler.cpp
  integrator.cpp
  thrusters.cpp
  attitude_controller.cpp
  attitude_command.cpp
  actuator_sim.cpp
  actuator_sim_snapshot.cpp)
target_link_libraries(gnc_spacecraft PUBLIC gnc_ephemeris gnc_config gnc_snapshot)
gnc_warnings(gnc_spacecraft)
