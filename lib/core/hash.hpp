#pragma once
// The one place triax hashes bytes: XXH3-64, printed as 16 hex digits. Run
// keys, program and file fingerprints, artifact data hashes (io/data_hash)
// and state hashes (io/content_hash) are all built from these.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace triax::core {

std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed = 0);
// "%016llx": the form every hash takes in files and messages.
std::string hex(std::uint64_t value);
// hex(hash_bytes(text)).
std::string text_hash(const std::string& text);
// Of the file's bytes, read in blocks. InputError naming the file if it is
// a directory or cannot be read.
std::string file_hash(const std::string& path);

// Bytes fed piece by piece; equals hash_bytes of their concatenation.
class StreamHash {
 public:
  StreamHash();
  ~StreamHash();
  StreamHash(const StreamHash&) = delete;
  StreamHash& operator=(const StreamHash&) = delete;
  void add(const void* data, std::size_t size);
  std::uint64_t value() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace triax::core
