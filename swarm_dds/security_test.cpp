#include "swarm_dds/security.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarm_dds/participant.h"

namespace swarm::dds {
namespace {

SecurityIdentity Files() {
  SecurityIdentity id;
  id.identity_ca = "/k/ca.pem";
  id.certificate = "/k/cert.pem";
  id.private_key = "/k/key.pem";
  id.permissions_ca = "/k/pca.pem";
  id.governance = "/k/gov.p7s";
  id.permissions = "/k/perm.p7s";
  return id;
}

std::vector<std::string> Lines(const PropertyList& list) {
  std::vector<std::string> out;
  for (const auto& [name, value] : list) out.push_back(name + "=" + value);
  return out;
}

// The property names are what each vendor's documentation spells (Fast DDS
// "Security", Cyclone "DDS Security"): a wrong one is ignored or refused at
// participant creation, far from here.
TEST(SecurityProperties, FastDdsNamesTheBuiltinPlugins) {
  EXPECT_EQ(Lines(SecurityProperties(Vendor::kFastDds, Files())),
            (std::vector<std::string>{
                "dds.sec.auth.plugin=builtin.PKI-DH",
                "dds.sec.auth.builtin.PKI-DH.identity_ca=file:///k/ca.pem",
                "dds.sec.auth.builtin.PKI-DH.identity_certificate=file:///k/cert.pem",
                "dds.sec.auth.builtin.PKI-DH.private_key=file:///k/key.pem",
                "dds.sec.access.plugin=builtin.Access-Permissions",
                "dds.sec.access.builtin.Access-Permissions.permissions_ca=file:///k/pca.pem",
                "dds.sec.access.builtin.Access-Permissions.governance=file:///k/gov.p7s",
                "dds.sec.access.builtin.Access-Permissions.permissions=file:///k/perm.p7s",
                "dds.sec.crypto.plugin=builtin.AES-GCM-GMAC",
            }));
}

TEST(SecurityProperties, CycloneLoadsThePluginLibraries) {
  std::vector<std::string> lines = Lines(SecurityProperties(Vendor::kCycloneDds, Files()));
  // The libraries' folder is the build machine's; keep the file name.
  for (std::string& l : lines) {
    const auto eq = l.find('=');
    const auto slash = l.rfind('/');
    if (l.find(".library.path=") != std::string::npos && slash != std::string::npos && slash > eq) {
      l = l.substr(0, eq + 1) + l.substr(slash + 1);
    }
  }
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "dds.sec.auth.library.path=libdds_security_auth.so",
                       "dds.sec.auth.library.init=init_authentication",
                       "dds.sec.auth.library.finalize=finalize_authentication",
                       "dds.sec.auth.identity_ca=file:/k/ca.pem",
                       "dds.sec.auth.identity_certificate=file:/k/cert.pem",
                       "dds.sec.auth.private_key=file:/k/key.pem",
                       "dds.sec.access.library.path=libdds_security_ac.so",
                       "dds.sec.access.library.init=init_access_control",
                       "dds.sec.access.library.finalize=finalize_access_control",
                       "dds.sec.access.permissions_ca=file:/k/pca.pem",
                       "dds.sec.access.governance=file:/k/gov.p7s",
                       "dds.sec.access.permissions=file:/k/perm.p7s",
                       "dds.sec.crypto.library.path=libdds_security_crypto.so",
                       "dds.sec.crypto.library.init=init_crypto",
                       "dds.sec.crypto.library.finalize=finalize_crypto",
                   }));
}

}  // namespace
}  // namespace swarm::dds
