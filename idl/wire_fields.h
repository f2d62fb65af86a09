// The fields of every wire struct, written once: one X-macro list per struct
// of idl/swarm.idl, in IDL order, each entry F(type, name, default) with its
// unit and frame. wire_types.h defines the plain structs from these lists;
// everything that maps a struct field by field uses them too, so a field
// added here (and in swarm.idl) reaches all of them:
//   - both vendors' converters (swarm_dds/fastdds, swarm_dds/cyclonedds),
//   - wire::ForEachField (wire_types.h), the visitor behind the JSON lines of
//     `swarm-gs echo`, the log writer's sample columns and the controller
//     parameters' name/value table (spec/controller_params_io.h).
// The log schema (ground_station/log/schema.sql) still needs its columns.
//
// Units are SI (suffixes _m, _rad, _s, _m_s, _ns). Frames: right-handed, x
// forward, y left, yaw counter-clockwise; "odom" is a robot's own
// dead-reckoned frame (origin and zero heading where it stood at START),
// "mocap" the arena frame of the motion capture.
//
// Only wire_types.h includes this file.
#pragma once

// Every struct of the IDL, nested ones first. S(Name) for each; a struct's
// list is SWARM_FIELDS_<Name>.
#define SWARM_WIRE_STRUCTS(S) \
  S(Pose2D)                   \
  S(ControllerParams)         \
  S(OdometryCalibration)      \
  S(RobotCalibration)         \
  S(TrialCommand)             \
  S(AgentStatus)              \
  S(Telemetry)                \
  S(RobotEvent)               \
  S(MocapPose)                \
  S(VirtualProximity)         \
  S(BodySensors)              \
  S(BodyCommand)

// A planar pose; the frame is the containing message's.
#define SWARM_FIELDS_Pose2D(F)                                                     \
  F(double, x_m, 0.0)     /* along the frame's x axis, m */                        \
  F(double, y_m, 0.0)     /* along the frame's y axis, m */                        \
  F(double, yaw_rad, 0.0) /* heading, CCW from +x, rad, wrapped to [-pi, pi] */

// The controller's parameters; defaults are the thesis's (swarm.idl says
// what each one is).
#define SWARM_FIELDS_ControllerParams(F)                                                      \
  F(double, rho, 0.97)                              /* wrapped-Cauchy concentration, (0, 1) */ \
  F(double, dead_band_rad, 5.0 * 3.14159265358979323846 / 180.0)   /* |turn| below this becomes 0 */          \
  F(double, step_lambda_m, 0.15)                    /* exponential step scale */               \
  F(double, step_min_m, 0.07)                       /* step clamp low */                       \
  F(double, step_max_m, 0.50)                       /* step clamp high */                      \
  F(double, turn_rate_rad_s, 100.0 * 3.14159265358979323846 / 180.0) /* 1 deg per 10 ms tick */               \
  F(double, speed_m_s, 0.1)                         /* 1 mm per 10 ms tick */                  \
  F(uint16_t, ir_threshold, 200)                    /* raw IR value of an obstacle */          \
  F(uint16_t, debounce_ticks, 4)                    /* ticks a detection must persist */       \
  F(uint16_t, camera_timeout_ticks, 50)             /* ticks to wait for the camera */         \
  F(double, detect_range_m, 0.03)                   /* sensing distance beyond the radius */   \
  F(double, robot_radius_m, 0.035)                  /* body radius */                          \
  F(double, impact_range_m, 0.15)                   /* collision point's banned radius */      \
  F(double, memory_time_s, 120.0)                   /* robot-point memory after escape */      \
  F(RepelMethod, repel_method, RepelMethod::kTurnBack)                                         \
  F(double, turn_back_jitter_rad, 30.0 * 3.14159265358979323846 / 180.0)   /* jitter half width */            \
  F(double, random_range_width_rad, 90.0 * 3.14159265358979323846 / 180.0) /* random range full width */      \
  F(double, braitenberg_gain, 0.0001)               /* wheel m/s per raw IR unit */            \
  F(bool, banned_repel_boundary, false)             /* also repel boundary points */           \
  F(CollisionOffset, collision_offset, CollisionOffset::kText)                                 \
  F(OdometryMode, odometry, OdometryMode::kTime)                                               \
  F(double, wheel_radius_m, 0.0205)                 /* encoder odometry */                     \
  F(double, axle_m, 0.053)                          /* encoder odometry: wheel separation */   \
  F(uint32_t, steps_per_rev, 1000)                  /* encoder odometry */                     \
  F(DebounceMode, debounce_mode, DebounceMode::kText)                                          \
  F(bool, camera_none_robot, false)                 /* no camera answer counts as a robot */   \
  F(BannedTurn, banned_turn, BannedTurn::kReflect)                                             \
  F(double, boundary_distance_m, 0.0)               /* 0: impact_range_m */                    \
  F(double, repel_distance_m, 0.0)                  /* 0: impact_range_m */                    \
  F(DeadEndEscape, dead_end_escape, DeadEndEscape::kOff)                                       \
  F(uint16_t, escape_repels, 3)                     /* retreat: repels that make a dead end */ \
  F(double, escape_window_s, 10.0)                  /* retreat: ... within this time */        \
  F(double, escape_radius_m, 0.15)                  /* retreat: ... within this distance */    \
  F(double, escape_step_m, 0.30)                    /* retreat: the step out */                \
  F(bool, heading_side_repel, false)                /* Figure 2-2: no repel at >= 90 deg */

// A robot's odometry calibration (`swarm-gs calibrate`), neutral 1, 1, 0.
#define SWARM_FIELDS_OdometryCalibration(F)                                          \
  F(double, distance_scale, 1.0)      /* true / nominal distance, (0, 10) */         \
  F(double, turn_scale, 1.0)          /* true / nominal turn, (0, 10) */             \
  F(double, curvature_rad_per_m, 0.0) /* heading drift per metre, CCW positive */

// One robot's calibration for one odometry mode, carried in TrialCommand.
#define SWARM_FIELDS_RobotCalibration(F)                                     \
  F(std::string, robot_id, {})                                               \
  F(OdometryMode, odometry, OdometryMode::kTime) /* the mode the fit is for */ \
  F(OdometryCalibration, calibration, {})

// swarm/trial, keyed by trial_id.
#define SWARM_FIELDS_TrialCommand(F)                                                     \
  F(std::string, trial_id, {})                                                           \
  F(TrialAction, action, TrialAction::kPrepare)                                          \
  F(uint32_t, seq, 0)                         /* +1 per command of the trial */          \
  F(int64_t, t_ns, 0)                         /* ground station CLOCK_REALTIME, ns */    \
  F(ControllerParams, params, {})                                                        \
  F(std::vector<std::string>, robot_ids, {}) /* robots taking part */                    \
  F(uint64_t, seed, 0)                        /* trial seed */                           \
  F(double, duration_s, 0.0)                  /* planned duration, 0 = until STOP */     \
  F(std::vector<RobotCalibration>, calibrations, {}) /* per robot, for params.odometry */

// swarm/status, keyed by robot_id.
#define SWARM_FIELDS_AgentStatus(F)                                                 \
  F(std::string, robot_id, {})                                                      \
  F(AgentKind, kind, AgentKind::kReal)                                              \
  F(AgentState, state, AgentState::kIdle)                                           \
  F(std::string, trial_id, {})      /* empty when idle */                           \
  F(std::string, dds_vendor, {})    /* "fastdds" | "cyclonedds" */                  \
  F(std::string, mocap_subject, {}) /* may be empty */                              \
  F(std::string, host, {})          /* host name of the agent process */            \
  F(uint64_t, instance_id, 0)       /* random per process start, 0 = not set */     \
  F(int64_t, t_ns, 0)               /* agent clock, ns since START (0 before) */    \
  F(uint32_t, overruns, 0)          /* control ticks over their 10 ms slot */       \
  F(std::string, message, {})       /* human-readable detail */

// swarm/telemetry, keyed by robot_id.
#define SWARM_FIELDS_Telemetry(F)                                                  \
  F(std::string, robot_id, {})                                                     \
  F(std::string, trial_id, {})                                                     \
  F(uint32_t, seq, 0)               /* +1 per sample */                            \
  F(int64_t, t_ns, 0)               /* robot clock, ns since START */              \
  F(Pose2D, pose, {})               /* dead-reckoned, odom frame */                \
  F(FsmState, fsm_state, FsmState::kStopped)                                       \
  F(IrReadings, ir, {})             /* raw IR, index = e-puck sensor number */     \
  F(double, wheel_left_m_s, 0.0)    /* commanded */                                \
  F(double, wheel_right_m_s, 0.0)   /* commanded */                                \
  F(uint16_t, memory_size, 0)       /* collision points in memory (all kinds) */   \
  F(uint16_t, memory_robot, 0)      /* of which robot points */                    \
  F(uint16_t, memory_boundary, 0)   /* of which boundary points */                 \
  F(double, odom_distance_m, 0.0)   /* dead-reckoned distance since START */       \
  F(uint32_t, overruns, 0)          /* control ticks that overran */               \
  F(uint64_t, tick, 0)              /* controller ticks since START */

// swarm/events, keyed by robot_id.
#define SWARM_FIELDS_RobotEvent(F)                                                 \
  F(std::string, robot_id, {})                                                     \
  F(std::string, trial_id, {})                                                     \
  F(uint32_t, seq, 0)               /* +1 per event; gaps mean loss */             \
  F(int64_t, t_ns, 0)               /* robot clock, ns since START */              \
  F(EventKind, kind, EventKind::kObstacleConfirmed)                                \
  F(Pose2D, pose, {})               /* robot's pose at the event, odom frame */    \
  F(double, point_x_m, 0.0)         /* collision point, odom frame */              \
  F(double, point_y_m, 0.0)                                                        \
  F(ObstacleKind, obstacle_kind, ObstacleKind::kUnknown)                           \
  F(CameraClass, camera_class, CameraClass::kNone) /* raw camera answer */         \
  F(int16_t, sensor, -1)            /* IR sensor 0-7, -1 if none */                \
  F(double, angle_rad, 0.0)         /* repel turn, CCW positive */                 \
  F(uint32_t, memory_size, 0)       /* points in memory after the event */         \
  F(std::string, detail, {})        /* free text */

// mocap/pose, keyed by subject.
#define SWARM_FIELDS_MocapPose(F)                                                  \
  F(std::string, subject, {})                                                      \
  F(uint64_t, frame, 0)             /* mocap frame number */                       \
  F(int64_t, t_ns, 0)               /* frame time on the mocap clock, ns */        \
  F(double, x_m, 0.0)               /* position, mocap frame */                    \
  F(double, y_m, 0.0)                                                              \
  F(double, z_m, 0.0)                                                              \
  F(double, qx, 0.0)                /* orientation quaternion, mocap frame */      \
  F(double, qy, 0.0)                                                               \
  F(double, qz, 0.0)                                                               \
  F(double, qw, 1.0)                                                               \
  F(bool, occluded, false)          /* true: the pose fields are not valid */

// sim/virtual_ir, keyed by robot_id (the real robot the readings are for).
#define SWARM_FIELDS_VirtualProximity(F)                                           \
  F(std::string, robot_id, {})                                                     \
  F(int64_t, t_ns, 0)               /* sim clock, ns since START */                \
  F(IrReadings, ir, {})             /* raw IR the virtual robots would cause */

// A remote body's sensor frame, world -> robot_agent --body sim.
#define SWARM_FIELDS_BodySensors(F)                                                \
  F(std::string, robot_id, {})                                                     \
  F(uint64_t, tick, 0)              /* world tick of the frame */                  \
  F(int64_t, t_ns, 0)               /* sim clock, ns since START */                \
  F(IrReadings, ir, {})             /* raw IR */                                   \
  F(CameraClass, camera_class, CameraClass::kNone) /* NONE: no answer ready */     \
  F(int32_t, steps_left, 0)         /* cumulative wheel steps */                   \
  F(int32_t, steps_right, 0)

// A remote body's wheel command, robot_agent --body sim -> world.
#define SWARM_FIELDS_BodyCommand(F)                                                \
  F(std::string, robot_id, {})                                                     \
  F(uint64_t, tick, 0)              /* world tick the command answers */           \
  F(double, wheel_left_m_s, 0.0)    /* commanded */                                \
  F(double, wheel_right_m_s, 0.0)                                                  \
  F(bool, camera_request, false)    /* ask the camera for a classification */
