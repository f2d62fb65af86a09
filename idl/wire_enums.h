// The enumerators of every enum of idl/swarm.idl, written once: one X-macro
// list per enum, in IDL order (values 0, 1, ...), each entry E(cpp, NAME)
// with the C++ enumerator and the IDL enumerator without its prefix
// (kObstacleConfirmed, OBSTACLE_CONFIRMED for EV_OBSTACLE_CONFIRMED).
// wire_types.h defines the enum classes from these lists, wire_names.h their
// name tables; swarm.idl says what each enumerator means.
//
// Only wire_types.h and wire_names.h include this file.
#pragma once

// Every enum of the IDL. X(Name) for each; an enum's list is SWARM_ENUM_<Name>.
#define SWARM_WIRE_ENUMS(X) \
  X(TrialAction)            \
  X(RepelMethod)            \
  X(OdometryMode)           \
  X(CollisionOffset)        \
  X(DebounceMode)           \
  X(BannedTurn)             \
  X(DeadEndEscape)          \
  X(AgentKind)              \
  X(AgentState)             \
  X(FsmState)               \
  X(EventKind)              \
  X(ObstacleKind)           \
  X(CameraClass)

#define SWARM_ENUM_TrialAction(E) E(kPrepare, PREPARE) E(kStart, START) E(kStop, STOP) E(kAbort, ABORT)

// Repel methods of thesis s.2.2.3 / s.3.2 and appendix 8.1.
#define SWARM_ENUM_RepelMethod(E)                                                         \
  E(kTurnBack, TURN_BACK) E(kHeading, HEADING) E(kRandomRange, RANDOM_RANGE) \
  E(kBraitenberg, BRAITENBERG) E(kSensorTable, SENSOR_TABLE)

#define SWARM_ENUM_OdometryMode(E) E(kTime, TIME) E(kEncoder, ENCODER)
#define SWARM_ENUM_CollisionOffset(E) E(kText, TEXT) E(kAppendix, APPENDIX)
#define SWARM_ENUM_DebounceMode(E) E(kText, TEXT) E(kConsecutive, CONSECUTIVE) E(kAppendix, APPENDIX)
#define SWARM_ENUM_BannedTurn(E) E(kReflect, REFLECT) E(kTangent, TANGENT) E(kAppendix, APPENDIX)
#define SWARM_ENUM_DeadEndEscape(E) E(kOff, OFF) E(kRetreat, RETREAT)

#define SWARM_ENUM_AgentKind(E) E(kReal, REAL) E(kSim, SIM)
#define SWARM_ENUM_AgentState(E) \
  E(kIdle, IDLE) E(kReady, READY) E(kRunning, RUNNING) E(kFinished, FINISHED) E(kFault, FAULT)

// Controller FSM states (thesis Figures 3-1, 3-4, 3-7).
#define SWARM_ENUM_FsmState(E)                                                         \
  E(kChooseAngle, CHOOSE_ANGLE)   /* 1.a */                                            \
  E(kTurning, TURNING)            /* 1.b */                                            \
  E(kChooseStep, CHOOSE_STEP)     /* 2.a */                                            \
  E(kMoving, MOVING)              /* 2.b */                                            \
  E(kDebounce, DEBOUNCE)          /* 3.a confirming a detection */                     \
  E(kFaceObstacle, FACE_OBSTACLE) /* 3.b turning to face it */                         \
  E(kCameraWait, CAMERA_WAIT)     /* 3.b waiting for the classification */             \
  E(kRepelTurn, REPEL_TURN)       /* 3.c / 5.a turning to the repel angle */           \
  E(kRepelMove, REPEL_MOVE)       /* 3.c / 5.b moving away */                          \
  E(kStopped, STOPPED)            /* not running (before START, after STOP) */

// AGENT_LOST and HANDOVER are the ground station's (WrittenByGroundStation).
#define SWARM_ENUM_EventKind(E)                                                        \
  E(kObstacleConfirmed, OBSTACLE_CONFIRMED)                                            \
  E(kCameraResult, CAMERA_RESULT)                                                      \
  E(kPointStored, POINT_STORED)                                                        \
  E(kPointDuplicate, POINT_DUPLICATE)                                                  \
  E(kPointEscaped, POINT_ESCAPED)                                                      \
  E(kPointForgotten, POINT_FORGOTTEN)                                                  \
  E(kRepelObstacle, REPEL_OBSTACLE)                                                    \
  E(kRepelBanned, REPEL_BANNED)                                                        \
  E(kTrialStart, TRIAL_START)                                                          \
  E(kTrialStop, TRIAL_STOP)                                                            \
  E(kAgentLost, AGENT_LOST)                                                            \
  E(kFault, FAULT)                                                                     \
  E(kHandover, HANDOVER) /* a sim stand-in took the robot over */

#define SWARM_ENUM_ObstacleKind(E) E(kUnknown, UNKNOWN) E(kRobot, ROBOT) E(kBoundary, BOUNDARY)
#define SWARM_ENUM_CameraClass(E) E(kNone, NONE) E(kRobot, ROBOT) E(kBoundary, BOUNDARY) E(kNeither, NEITHER)
