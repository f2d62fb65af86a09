// A lab's DDS Security keys: the trial CA, the signed governance, and one
// identity folder per participant (certificate, private key, signed
// permissions), in the layout swarm_dds/security.h reads for both vendors.
//
//   KEYS_DIR/ca/                 the CAs' certificates and private keys (stay on the ground station)
//   KEYS_DIR/governance.xml      the domain's rules, and governance.p7s signed by the permissions CA
//   KEYS_DIR/revoked.txt         identities revoked: "NAME SERIAL UTC" per line
//   KEYS_DIR/NAME/               an identity folder: hand it to the participant (--security KEYS_DIR/NAME)
//
// Governance (domain ids 0..230): only authenticated participants join;
// `swarm/trial` and `swarm/status` are signed; telemetry, events, mocap and
// the sim topics are access-controlled and, as LabOptions::streams says,
// also signed or encrypted; anything else is access-controlled.
//
// Permissions by role (a robot's writers are in its partition
// "swarm.robot.NAME", the others' in "swarm.ROLE.NAME"; everyone reads in "*"):
//   robot           writes swarm/status, swarm/telemetry, swarm/events, sim/body_command, in its own partition only
//   ground-station  writes swarm/trial
//   mocap           writes mocap/pose
//   sim             writes what robots write, for any robot, plus mocap/pose, sim/virtual_ir, sim/body_sensors
//   observer        writes nothing
// Every role reads every topic. Readers drop samples of a robot's partition
// whose robot id is not the partition's (swarm_dds WriterMayClaim).
//
// Keys are ECDSA P-256, certificates and signatures SHA-256, made with
// OpenSSL's libcrypto. Errors throw std::runtime_error naming the file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "idl/enum_names.h"

namespace swarm::keys {

enum class Role { kRobot, kGroundStation, kMocap, kSim, kObserver };
inline constexpr auto kRoleNames = MakeEnumNames<Role>("robot", "ground-station", "mocap", "sim", "observer");

// "robot" | "ground-station" | "mocap" | "sim" | "observer"; throws
// std::invalid_argument naming the value.
Role ParseRole(std::string_view name);
std::string_view RoleName(Role role);

// What protects the streams (telemetry, events, mocap, sim topics) beyond
// access control: nothing (only authenticated participants of the lab
// match), a signature (HMAC) on every sample, or encryption (AES-GCM).
enum class StreamProtection { kAuthenticated, kSigned, kEncrypted };
inline constexpr auto kStreamProtectionNames = MakeEnumNames<StreamProtection>("authenticated", "signed", "encrypted");

// "authenticated" | "signed" | "encrypted"; throws std::invalid_argument.
StreamProtection ParseStreamProtection(std::string_view name);

struct LabOptions {
  StreamProtection streams = StreamProtection::kAuthenticated;
  int ca_valid_days = 3650;
};

// Creates KEYS_DIR with the CAs and the signed governance. Refuses an
// existing, non-empty KEYS_DIR.
void InitLab(const std::string& keys_dir, const LabOptions& options);

struct IdentityOptions {
  Role role = Role::kObserver;
  int valid_days = 365;
  // Validity window instead of [now, now + valid_days] (tests: an expired
  // or a not-yet-valid certificate), Unix seconds.
  std::optional<int64_t> not_before_unix_s;
  std::optional<int64_t> not_after_unix_s;
};

// Issues NAME's certificate and signed permissions into KEYS_DIR/NAME
// (replacing an earlier identity of that name). NAME is [A-Za-z0-9_.-]+, a
// robot's NAME is its robot id. Returns the identity folder.
std::string AddIdentity(const std::string& keys_dir, const std::string& name, const IdentityOptions& options);

// The partition an identity's writers are in.
std::string PartitionFor(Role role, const std::string& name);

struct IdentityInfo {
  std::string name;
  std::string role;
  std::string subject;
  std::string serial;  // hex
  int64_t not_after_unix_s = 0;
  bool expired = false;
  bool revoked = false;
};

// The identities of KEYS_DIR (folders and revoked ones), by name.
std::vector<IdentityInfo> ListIdentities(const std::string& keys_dir);

// Revokes NAME: the line in revoked.txt, the folder's private key deleted.
// The certificate stays valid to peers that already hold it until it
// expires (neither vendor's builtin plugin checks revocation here): rotate
// the lab's keys to cut it off at once (swarm_dds/README.md).
void RevokeIdentity(const std::string& keys_dir, const std::string& name);

// `unix_s` in UTC, as strftime's `strftime_format` says (validity dates,
// revocation times, `keys list`).
std::string FormatUtc(int64_t unix_s, const char* strftime_format);

// Whether KEYS_DIR/NAME holds a usable identity (present, not expired, not revoked).
bool HasValidIdentity(const std::string& keys_dir, const std::string& name);

// KEYS_DIR/NAME, issued with `role` first when it is missing or expired.
// Throws when NAME is revoked or holds another role.
std::string EnsureIdentity(const std::string& keys_dir, const std::string& name, Role role);

}  // namespace swarm::keys
