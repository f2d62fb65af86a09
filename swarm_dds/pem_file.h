// One PEM object (a certificate, a private key) read from a file with
// OpenSSL: for the identity checks of swarm_dds/security.cpp and the lab's
// keys (ground_station/keys), each with its own error messages. Needs
// OpenSSL's libcrypto (OpenSSL::Crypto) linked by the user.
#pragma once

#include <openssl/bio.h>

#include <memory>
#include <string>

namespace swarm::dds {

// The object in the file at `path`, read by OpenSSL's `read`
// (PEM_read_bio_X509, PEM_read_bio_PrivateKey) into a `Ptr` (a unique_ptr
// that frees it). Throws cannot_open() when the file does not open and
// not_pem() when it holds no such object (OpenSSL's error queue says why).
template <typename Ptr, typename Read, typename CannotOpen, typename NotPem>
Ptr ReadPemFile(const std::string& path, Read read, CannotOpen cannot_open, NotPem not_pem) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(path.c_str(), "r"), BIO_free);
  if (!bio) throw cannot_open();
  Ptr object(read(bio.get(), nullptr, nullptr, nullptr));
  if (!object) throw not_pem();
  return object;
}

}  // namespace swarm::dds
