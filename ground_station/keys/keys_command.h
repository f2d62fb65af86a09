// The `keys` subcommand of swarm-gs: a lab's DDS Security keys (keys.h).
//
//   keys init KEYS_DIR [--streams authenticated|signed|encrypted] [--days N]
//                                                    the trial CA and the signed governance
//   keys add KEYS_DIR NAME --role ROLE [--days N]   an identity folder KEYS_DIR/NAME
//   keys list KEYS_DIR                               identities, roles, expiry, revoked
//   keys revoke KEYS_DIR NAME                        revoke NAME (keys.h: what that does)
//
// Exit codes: 0 done, 1 error (message on stderr), 2 usage.
#pragma once

#include <memory>

#include "ground_station/subcommand/subcommand.h"

namespace swarm::keys {

// Registers "keys" and its init/add/list/revoke on `app`.
std::unique_ptr<cli::Subcommand> AddKeysCommand(CLI::App& app);

}  // namespace swarm::keys
