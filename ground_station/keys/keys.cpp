#include "ground_station/keys/keys.h"

#include <openssl/bio.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "swarm_dds/pem_file.h"
#include "swarm_dds/security.h"
#include "swarm_dds/topics.h"

namespace swarm::keys {
namespace {

namespace fs = std::filesystem;

// --- OpenSSL ownership -------------------------------------------------------------
struct Free {
  void operator()(X509* p) const { X509_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(BIO* p) const { BIO_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(X509_EXTENSION* p) const { X509_EXTENSION_free(p); }
};
using X509Ptr = std::unique_ptr<X509, Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Free>;
using BioPtr = std::unique_ptr<BIO, Free>;

std::runtime_error SslError(const std::string& what) {
  const unsigned long code = ERR_get_error();
  char buf[256] = "unknown OpenSSL error";
  if (code != 0) ERR_error_string_n(code, buf, sizeof buf);
  ERR_clear_error();
  return std::runtime_error("keys: " + what + ": " + buf);
}

constexpr const char* kCaFolder = "ca";
constexpr const char* kIdentityCa = "identity_ca.pem";
constexpr const char* kIdentityCaKey = "identity_ca.key.pem";
constexpr const char* kPermissionsCa = "permissions_ca.pem";
constexpr const char* kPermissionsCaKey = "permissions_ca.key.pem";
constexpr const char* kRevoked = "revoked.txt";

// --- files -------------------------------------------------------------------------
void WriteText(const fs::path& path, const std::string& text, bool secret = false) {
  {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw std::runtime_error("keys: cannot write " + path.string());
    out << text;
    if (!out) throw std::runtime_error("keys: cannot write " + path.string());
  }
  fs::permissions(path, secret ? fs::perms::owner_read | fs::perms::owner_write
                               : fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                                     fs::perms::others_read);
}

std::string BioText(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string CertPem(X509* cert) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_X509(bio.get(), cert) != 1) throw SslError("cannot encode a certificate");
  return BioText(bio.get());
}

std::string KeyPem(EVP_PKEY* key) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    throw SslError("cannot encode a private key");
  }
  return BioText(bio.get());
}

X509Ptr ReadCert(const fs::path& path) {
  return dds::ReadPemFile<X509Ptr>(
      path.string(), PEM_read_bio_X509, [&] { return std::runtime_error("keys: cannot read " + path.string()); },
      [&] { return SslError(path.string() + " is not a PEM certificate"); });
}

KeyPtr ReadKey(const fs::path& path) {
  return dds::ReadPemFile<KeyPtr>(
      path.string(), PEM_read_bio_PrivateKey, [&] { return std::runtime_error("keys: cannot read " + path.string()); },
      [&] { return SslError(path.string() + " is not a PEM private key"); });
}

// --- certificates ------------------------------------------------------------------
KeyPtr NewKey() {
  KeyPtr key(EVP_EC_gen("P-256"));
  if (!key) throw SslError("cannot generate an EC P-256 key");
  return key;
}

void AddExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  std::unique_ptr<X509_EXTENSION, Free> ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  if (!ext || X509_add_ext(cert, ext.get(), -1) != 1) throw SslError(std::string("cannot add extension ") + value);
}

struct CertRequest {
  std::string common_name;
  int64_t not_before_unix_s = 0;
  int64_t not_after_unix_s = 0;
  bool is_ca = false;
};

// A certificate for `key`, signed by `issuer_key` (self-signed when
// `issuer` is null).
X509Ptr IssueCert(const CertRequest& req, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key) {
  X509Ptr cert(X509_new());
  X509_set_version(cert.get(), 2);  // v3
  uint64_t serial = 0;
  RAND_bytes(reinterpret_cast<unsigned char*>(&serial), sizeof serial);
  ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert.get()), serial >> 1);  // positive
  ASN1_TIME_set(X509_getm_notBefore(cert.get()), static_cast<time_t>(req.not_before_unix_s));
  ASN1_TIME_set(X509_getm_notAfter(cert.get()), static_cast<time_t>(req.not_after_unix_s));
  X509_set_pubkey(cert.get(), key);
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(req.common_name.c_str()),
                             -1, -1, 0);
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509* signer = issuer ? issuer : cert.get();
  AddExtension(cert.get(), signer, NID_basic_constraints, req.is_ca ? "critical,CA:TRUE" : "critical,CA:FALSE");
  AddExtension(cert.get(), signer, NID_key_usage,
               req.is_ca ? "critical,keyCertSign,cRLSign,digitalSignature" : "critical,digitalSignature,keyAgreement");
  AddExtension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key, EVP_sha256()) == 0) throw SslError("cannot sign a certificate");
  return cert;
}

// An S/MIME clear-signed document, as `openssl smime -sign -text` writes
// it: what both vendors' Access-Permissions plugins read.
std::string SmimeSign(const std::string& document, X509* signer, EVP_PKEY* key) {
  BioPtr in(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  std::unique_ptr<PKCS7, Free> p7(PKCS7_sign(signer, key, nullptr, in.get(), flags));
  if (!p7) throw SslError("cannot sign");
  BioPtr out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) throw SslError("cannot write S/MIME");
  return BioText(out.get());
}

std::string XmlTime(int64_t unix_s) { return FormatUtc(unix_s, "%Y-%m-%dT%H:%M:%S"); }

int64_t UnixSeconds(const ASN1_TIME* t) {
  struct tm tm {};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return 0;
  return static_cast<int64_t>(timegm(&tm));
}

std::string SerialHex(X509* cert) {
  BIGNUM* bn = ASN1_INTEGER_to_BN(X509_get_serialNumber(cert), nullptr);
  char* hex = BN_bn2hex(bn);
  std::string out(hex);
  OPENSSL_free(hex);
  BN_free(bn);
  return out;
}

// --- governance and permissions ----------------------------------------------------
std::string_view TopicName(dds::TopicId id) { return dds::Topic(id).name; }

// Every domain id a secured participant may use: 0..230, Cyclone's access
// control refuses larger ones (the RTPS port mapping would allow 232).
const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

// `protection` applies to the whole submessage (metadata_protection_kind):
// it covers the serialized sample, and both vendors deliver with it on every
// topic. Payload protection (data_protection_kind) stays NONE: with it,
// Fast DDS 2.9 stops delivering swarm/status (SIGN: nothing arrives, even
// between two Fast DDS participants).
std::string TopicRule(std::string_view expression, const char* protection) {
  std::ostringstream o;
  o << "        <topic_rule>\n"
    << "          <topic_expression>" << expression << "</topic_expression>\n"
    << "          <enable_discovery_protection>false</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>false</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    << "          <metadata_protection_kind>" << protection << "</metadata_protection_kind>\n"
    << "          <data_protection_kind>NONE</data_protection_kind>\n"
    << "        </topic_rule>\n";
  return o.str();
}

std::string GovernanceXml(const LabOptions& options) {
  using dds::TopicId;
  const char* stream = options.streams == StreamProtection::kEncrypted ? "ENCRYPT"
                       : options.streams == StreamProtection::kSigned  ? "SIGN"
                                                                       : "NONE";
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- swarm harness lab governance: streams " << stream << " (swarm-gs keys init) -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n"
    << "    <domain_rule>\n"
    << "      " << kDomains << "\n"
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>NONE</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>NONE</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n"
    << TopicRule(TopicName(TopicId::kTrial), "SIGN") << TopicRule(TopicName(TopicId::kStatus), "SIGN");
  for (TopicId id : {TopicId::kTelemetry, TopicId::kEvents, TopicId::kMocap, TopicId::kVirtualIr,
                     TopicId::kBodySensors, TopicId::kBodyCommand}) {
    o << TopicRule(TopicName(id), stream);
  }
  o << TopicRule("*", "NONE") << "      </topic_access_rules>\n"
    << "    </domain_rule>\n"
    << "  </domain_access_rules>\n"
    << "</dds>\n";
  return o.str();
}

std::vector<dds::TopicId> WritableTopics(Role role) {
  using dds::TopicId;
  switch (role) {
    case Role::kRobot: return {TopicId::kStatus, TopicId::kTelemetry, TopicId::kEvents, TopicId::kBodyCommand};
    case Role::kGroundStation: return {TopicId::kTrial};
    case Role::kMocap: return {TopicId::kMocap};
    case Role::kSim:
      return {TopicId::kStatus, TopicId::kTelemetry, TopicId::kEvents, TopicId::kMocap, TopicId::kVirtualIr,
              TopicId::kBodySensors};
    case Role::kObserver: return {};
  }
  return {};
}

std::string PermissionsXml(const std::string& name, Role role, const std::string& subject, int64_t not_before,
                           int64_t not_after) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- swarm harness permissions of " << name << " (role " << RoleName(role) << ") -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n"
    << "    <grant name=\"" << name << "\">\n"
    << "      <subject_name>" << subject << "</subject_name>\n"
    << "      <validity><not_before>" << XmlTime(not_before) << "</not_before><not_after>" << XmlTime(not_after)
    << "</not_after></validity>\n"
    << "      <allow_rule>\n"
    << "        " << kDomains << "\n";
  const std::vector<dds::TopicId> topics = WritableTopics(role);
  if (!topics.empty()) {
    o << "        <publish>\n          <topics>";
    for (dds::TopicId id : topics) o << "<topic>" << TopicName(id) << "</topic>";
    o << "</topics>\n          <partitions><partition>" << PartitionFor(role, name)
      << "</partition></partitions>\n        </publish>\n";
  }
  o << "        <subscribe>\n          <topics><topic>*</topic></topics>\n"
    << "          <partitions><partition>" << dds::kReaderPartition << "</partition></partitions>\n"
    << "        </subscribe>\n"
    << "      </allow_rule>\n"
    << "      <default>DENY</default>\n"
    << "    </grant>\n"
    << "  </permissions>\n"
    << "</dds>\n";
  return o.str();
}

// --- the lab -------------------------------------------------------------------------
struct Ca {
  X509Ptr cert;
  KeyPtr key;
};

Ca LoadCa(const fs::path& keys_dir, const char* cert_file, const char* key_file) {
  const fs::path ca = keys_dir / kCaFolder;
  if (!fs::exists(ca / cert_file)) {
    throw std::runtime_error("keys: '" + keys_dir.string() +
                             "' holds no lab keys (missing ca/" + cert_file + "; make them with swarm-gs keys init)");
  }
  return {ReadCert(ca / cert_file), ReadKey(ca / key_file)};
}

void CheckName(const std::string& name) {
  static const std::regex kName("[A-Za-z0-9_.-]+");
  if (!std::regex_match(name, kName) || name == kCaFolder || name == "." || name == "..") {
    throw std::invalid_argument("keys: name '" + name + "' must be [A-Za-z0-9_.-]+ and not 'ca'");
  }
}

std::map<std::string, std::string> RevokedSerials(const fs::path& keys_dir) {
  std::map<std::string, std::string> out;  // serial -> name
  std::ifstream in(keys_dir / kRevoked);
  std::string name, serial, when;
  while (in >> name >> serial >> when) out[serial] = name;
  return out;
}

int64_t Now() { return static_cast<int64_t>(std::time(nullptr)); }

}  // namespace

std::string FormatUtc(int64_t unix_s, const char* strftime_format) {
  const time_t t = static_cast<time_t>(unix_s);
  struct tm tm {};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, strftime_format, &tm);
  return buf;
}

StreamProtection ParseStreamProtection(std::string_view name) {
  return kStreamProtectionNames.ParseOrThrow(name, "stream protection");
}

Role ParseRole(std::string_view name) { return kRoleNames.ParseOrThrow(name, "role"); }

std::string_view RoleName(Role role) { return kRoleNames.Name(role, "unknown"); }

std::string PartitionFor(Role role, const std::string& name) {
  if (role == Role::kRobot) return std::string(dds::kRobotPartitionPrefix) + name;
  return "swarm." + std::string(RoleName(role)) + "." + name;
}

void InitLab(const std::string& keys_dir, const LabOptions& options) {
  const fs::path dir(keys_dir);
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    throw std::runtime_error("keys: '" + keys_dir + "' exists and is not empty (one lab per folder)");
  }
  fs::create_directories(dir / kCaFolder);
  fs::permissions(dir / kCaFolder, fs::perms::owner_all);
  const int64_t now = Now();
  const int64_t until = now + int64_t{options.ca_valid_days} * 86400;
  KeyPtr id_key = NewKey();
  X509Ptr id_ca = IssueCert({"swarm harness identity CA", now - 60, until, true}, id_key.get(), nullptr, id_key.get());
  KeyPtr perm_key = NewKey();
  X509Ptr perm_ca =
      IssueCert({"swarm harness permissions CA", now - 60, until, true}, perm_key.get(), nullptr, perm_key.get());
  WriteText(dir / kCaFolder / kIdentityCa, CertPem(id_ca.get()));
  WriteText(dir / kCaFolder / kIdentityCaKey, KeyPem(id_key.get()), true);
  WriteText(dir / kCaFolder / kPermissionsCa, CertPem(perm_ca.get()));
  WriteText(dir / kCaFolder / kPermissionsCaKey, KeyPem(perm_key.get()), true);
  const std::string governance = GovernanceXml(options);
  WriteText(dir / "governance.xml", governance);
  WriteText(dir / "governance.p7s", SmimeSign(governance, perm_ca.get(), perm_key.get()));
  WriteText(dir / kRevoked, "");
}

std::string AddIdentity(const std::string& keys_dir, const std::string& name, const IdentityOptions& options) {
  CheckName(name);
  const fs::path dir(keys_dir);
  const Ca id_ca = LoadCa(dir, kIdentityCa, kIdentityCaKey);
  const Ca perm_ca = LoadCa(dir, kPermissionsCa, kPermissionsCaKey);
  const int64_t now = Now();
  const int64_t not_before = options.not_before_unix_s.value_or(now - 60);
  const int64_t not_after = options.not_after_unix_s.value_or(now + int64_t{options.valid_days} * 86400);
  if (not_after <= not_before) throw std::invalid_argument("keys: the validity window of '" + name + "' is empty");

  KeyPtr key = NewKey();
  X509Ptr cert = IssueCert({name, not_before, not_after, false}, key.get(), id_ca.cert.get(), id_ca.key.get());
  const std::string subject = "CN=" + name;
  const std::string permissions = PermissionsXml(name, options.role, subject, not_before, not_after);

  const fs::path out = dir / name;
  const fs::path staging = dir / (name + ".new");
  fs::remove_all(staging);
  fs::create_directories(staging);
  fs::permissions(staging, fs::perms::owner_all);
  WriteText(staging / "identity_ca.pem", CertPem(id_ca.cert.get()));
  WriteText(staging / "cert.pem", CertPem(cert.get()));
  WriteText(staging / "key.pem", KeyPem(key.get()), true);
  WriteText(staging / "permissions_ca.pem", CertPem(perm_ca.cert.get()));
  fs::copy_file(dir / "governance.p7s", staging / "governance.p7s");
  WriteText(staging / "permissions.xml", permissions);
  WriteText(staging / "permissions.p7s", SmimeSign(permissions, perm_ca.cert.get(), perm_ca.key.get()));
  WriteText(staging / "partition", PartitionFor(options.role, name) + "\n");
  WriteText(staging / "role", std::string(RoleName(options.role)) + "\n");
  fs::remove_all(out);
  fs::rename(staging, out);
  return out.string();
}

std::vector<IdentityInfo> ListIdentities(const std::string& keys_dir) {
  const fs::path dir(keys_dir);
  if (!fs::exists(dir / kCaFolder)) {
    throw std::runtime_error("keys: '" + keys_dir + "' holds no lab keys (make them with swarm-gs keys init)");
  }
  const std::map<std::string, std::string> revoked = RevokedSerials(dir);
  std::vector<IdentityInfo> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (!e.is_directory() || !fs::exists(e.path() / "cert.pem")) continue;
    X509Ptr cert = ReadCert(e.path() / "cert.pem");
    IdentityInfo info;
    info.name = e.path().filename().string();
    std::ifstream(e.path() / "role") >> info.role;
    info.subject = "CN=" + info.name;
    info.serial = SerialHex(cert.get());
    info.not_after_unix_s = UnixSeconds(X509_get0_notAfter(cert.get()));
    info.expired = info.not_after_unix_s < Now();
    info.revoked = revoked.count(info.serial) > 0;
    out.push_back(info);
  }
  std::sort(out.begin(), out.end(), [](const IdentityInfo& a, const IdentityInfo& b) { return a.name < b.name; });
  return out;
}

void RevokeIdentity(const std::string& keys_dir, const std::string& name) {
  CheckName(name);
  const fs::path folder = fs::path(keys_dir) / name;
  if (!fs::exists(folder / "cert.pem")) {
    throw std::runtime_error("keys: no identity '" + name + "' in '" + keys_dir + "'");
  }
  X509Ptr cert = ReadCert(folder / "cert.pem");
  {
    std::ofstream out(fs::path(keys_dir) / kRevoked, std::ios::app);
    out << name << " " << SerialHex(cert.get()) << " " << FormatUtc(Now(), "%Y-%m-%dT%H:%M:%SZ") << "\n";
    if (!out) throw std::runtime_error("keys: cannot append to " + (fs::path(keys_dir) / kRevoked).string());
  }
  fs::remove(folder / "key.pem");
}

bool HasValidIdentity(const std::string& keys_dir, const std::string& name) {
  for (const IdentityInfo& i : ListIdentities(keys_dir)) {
    if (i.name == name) {
      return !i.expired && !i.revoked && fs::exists(fs::path(keys_dir) / name / "key.pem");
    }
  }
  return false;
}

std::string EnsureIdentity(const std::string& keys_dir, const std::string& name, Role role) {
  for (const IdentityInfo& i : ListIdentities(keys_dir)) {
    if (i.name != name) continue;
    if (i.revoked) throw std::runtime_error("keys: identity '" + name + "' in '" + keys_dir + "' is revoked");
    if (i.role != RoleName(role)) {
      throw std::runtime_error("keys: identity '" + name + "' in '" + keys_dir + "' has role " + i.role + ", not " +
                               std::string(RoleName(role)));
    }
    if (!i.expired) return (fs::path(keys_dir) / name).string();
  }
  IdentityOptions options;
  options.role = role;
  return AddIdentity(keys_dir, name, options);
}

}  // namespace swarm::keys
