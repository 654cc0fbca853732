#pragma once
/// \file
/// SHA-256 (FIPS 180-4, through OpenSSL's EVP) of a file, as lowercase hex: the checksums of
/// the shipped models.
#include <string>

namespace dfnf {

/// Throws dfnf::Error naming the file when it cannot be read.
std::string sha256_file(const std::string& path);
/// Of a byte string (for tests: sha256_hex("abc") is the FIPS example).
std::string sha256_hex(const std::string& bytes);

}  // namespace dfnf
