#include "core/sha256.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;

TEST_CASE("SHA-256 matches the FIPS 180-4 examples, in memory and from a file", "[core]") {
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  CHECK(sha256_hex(two_blocks) == "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  test::TempDir dir;
  const std::string million(1000000, 'a');
  test::write_text(dir.file("a.bin"), million);
  CHECK(sha256_file(dir.file("a.bin")) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  REQUIRE_THROWS_AS(sha256_file(dir.file("missing")), Error);
}
