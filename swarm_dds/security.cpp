#include "swarm_dds/security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "swarm_dds/participant.h"
#include "swarm_dds/pem_file.h"

#ifndef SWARM_CYCLONE_SECURITY_DIR
#define SWARM_CYCLONE_SECURITY_DIR ""
#endif

namespace swarm::dds {
namespace {

namespace fs = std::filesystem;

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
using X509Ptr = std::unique_ptr<X509, X509Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, KeyFree>;

std::runtime_error Bad(const std::string& dir, const std::string& what) {
  return std::runtime_error("security identity '" + dir + "': " + what);
}

std::string OpenSslError() {
  const unsigned long code = ERR_get_error();
  if (code == 0) return "unknown OpenSSL error";
  char buf[256];
  ERR_error_string_n(code, buf, sizeof buf);
  ERR_clear_error();
  return buf;
}

X509Ptr ReadCertificate(const std::string& dir, const std::string& path) {
  return ReadPemFile<X509Ptr>(
      path, PEM_read_bio_X509, [&] { return Bad(dir, "cannot open " + path); },
      [&] { return Bad(dir, path + " is not a PEM certificate (" + OpenSslError() + ")"); });
}

KeyPtr ReadPrivateKey(const std::string& dir, const std::string& path) {
  return ReadPemFile<KeyPtr>(
      path, PEM_read_bio_PrivateKey, [&] { return Bad(dir, "cannot open " + path); },
      [&] { return Bad(dir, path + " is not an unencrypted PEM private key (" + OpenSslError() + ")"); });
}

std::string Utc(const ASN1_TIME* t) {
  struct tm tm {};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "?";
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

int64_t UnixSeconds(const ASN1_TIME* t) {
  struct tm tm {};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return 0;
  return static_cast<int64_t>(timegm(&tm));
}

std::string Subject(X509* cert) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new(BIO_s_mem()), BIO_free);
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

// The certificate is valid now, issued by the CA, and matches the key.
void CheckCertificate(const SecurityIdentity& id, X509* cert, X509* ca, EVP_PKEY* key) {
  time_t now = std::time(nullptr);
  if (X509_cmp_time(X509_get0_notBefore(cert), &now) > 0) {
    throw Bad(id.dir, "certificate " + id.certificate + " is not valid before " + Utc(X509_get0_notBefore(cert)));
  }
  if (X509_cmp_time(X509_get0_notAfter(cert), &now) < 0) {
    throw Bad(id.dir, "certificate " + id.certificate + " expired on " + Utc(X509_get0_notAfter(cert)) +
                          " (issue a new one: swarm-gs keys add KEYS_DIR NAME --role ROLE)");
  }
  if (X509_cmp_time(X509_get0_notAfter(ca), &now) < 0) {
    throw Bad(id.dir, "identity CA " + id.identity_ca + " expired on " + Utc(X509_get0_notAfter(ca)));
  }
  EVP_PKEY* ca_key = X509_get0_pubkey(ca);
  if (ca_key == nullptr || X509_verify(cert, ca_key) != 1) {
    ERR_clear_error();
    throw Bad(id.dir, "certificate " + id.certificate + " was not issued by the identity CA " + id.identity_ca +
                          " (a certificate from another lab's keys?)");
  }
  if (X509_check_private_key(cert, key) != 1) {
    ERR_clear_error();
    throw Bad(id.dir, "private key " + id.private_key + " does not belong to certificate " + id.certificate);
  }
}

// Fast DDS takes file:// URIs, Cyclone file: ones (its parser would keep
// the "//"; harmless on Linux, but this is what its documentation uses).
std::string FileUri(Vendor vendor, const std::string& path) {
  return (vendor == Vendor::kFastDds ? "file://" : "file:") + path;
}

}  // namespace

SecurityIdentity LoadSecurityIdentity(const std::string& dir) {
  std::error_code ec;
  const fs::path root = fs::absolute(dir, ec);
  if (ec || !fs::is_directory(root)) {
    throw Bad(dir, "not a directory (make one with: swarm-gs keys add KEYS_DIR NAME --role ROLE)");
  }
  SecurityIdentity id;
  id.dir = root.string();
  auto file = [&](const char* name) {
    const fs::path p = root / name;
    if (!fs::is_regular_file(p)) throw Bad(dir, std::string("missing file ") + name);
    return p.string();
  };
  id.identity_ca = file("identity_ca.pem");
  id.certificate = file("cert.pem");
  id.private_key = file("key.pem");
  id.permissions_ca = file("permissions_ca.pem");
  id.governance = file("governance.p7s");
  id.permissions = file("permissions.p7s");
  std::ifstream(file("partition")) >> id.partition;
  if (id.partition.empty()) throw Bad(dir, "file 'partition' is empty");

  const X509Ptr cert = ReadCertificate(dir, id.certificate);
  const X509Ptr ca = ReadCertificate(dir, id.identity_ca);
  const KeyPtr key = ReadPrivateKey(dir, id.private_key);
  CheckCertificate(id, cert.get(), ca.get(), key.get());
  id.subject = Subject(cert.get());
  id.not_after_unix_s = UnixSeconds(X509_get0_notAfter(cert.get()));
  return id;
}

namespace {

// One of the three builtin plugins of DDS Security (authentication, access
// control, cryptography) and the files it is given. Both vendors use the same
// file property names; they differ in how the plugin is chosen (Fast DDS: a
// builtin name, which also prefixes the file properties; Cyclone: a library
// and its entry points).
struct SecurityPlugin {
  const char* section;        // dds.sec.<section>
  const char* fast_builtin;   // Fast DDS: builtin.<name>
  const char* cyclone_lib;    // Cyclone: libdds_security_<lib>.so
  const char* cyclone_entry;  // Cyclone: init_<entry>, finalize_<entry>
  std::vector<std::pair<const char*, std::string>> files;  // property name, path
};

void AddPlugin(Vendor vendor, const SecurityPlugin& p, PropertyList& out) {
  const std::string section = std::string("dds.sec.") + p.section;
  std::string file_prefix = section + ".";
  if (vendor == Vendor::kFastDds) {
    out.emplace_back(section + ".plugin", std::string("builtin.") + p.fast_builtin);
    file_prefix += std::string("builtin.") + p.fast_builtin + ".";
  } else {
    // Cyclone loads the plugins by path: Debian ships them outside the
    // linker's search path (the libddsc0debian folder, found at build time).
    const std::string lib = std::string(SWARM_CYCLONE_SECURITY_DIR) + (*SWARM_CYCLONE_SECURITY_DIR ? "/" : "");
    out.emplace_back(section + ".library.path", lib + "libdds_security_" + p.cyclone_lib + ".so");
    out.emplace_back(section + ".library.init", std::string("init_") + p.cyclone_entry);
    out.emplace_back(section + ".library.finalize", std::string("finalize_") + p.cyclone_entry);
  }
  for (const auto& [name, path] : p.files) out.emplace_back(file_prefix + name, FileUri(vendor, path));
}

}  // namespace

PropertyList SecurityProperties(Vendor vendor, const SecurityIdentity& id) {
  const SecurityPlugin plugins[] = {
      {"auth", "PKI-DH", "auth", "authentication",
       {{"identity_ca", id.identity_ca}, {"identity_certificate", id.certificate}, {"private_key", id.private_key}}},
      {"access", "Access-Permissions", "ac", "access_control",
       {{"permissions_ca", id.permissions_ca}, {"governance", id.governance}, {"permissions", id.permissions}}},
      {"crypto", "AES-GCM-GMAC", "crypto", "crypto", {}},
  };
  PropertyList out;
  for (const SecurityPlugin& p : plugins) AddPlugin(vendor, p, out);
  return out;
}

bool WriterMayClaim(std::string_view writer_partition, std::string_view key) {
  if (writer_partition.substr(0, kRobotPartitionPrefix.size()) != kRobotPartitionPrefix) return true;
  return writer_partition.substr(kRobotPartitionPrefix.size()) == key;
}

bool IsRobotKeyed(TopicId topic) {
  return topic == TopicId::kStatus || topic == TopicId::kTelemetry || topic == TopicId::kEvents ||
         topic == TopicId::kBodyCommand;
}

}  // namespace swarm::dds
