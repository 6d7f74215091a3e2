#include "core/hash.hpp"

#include <xxhash.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/input_error.hpp"

namespace triax::core {

std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed) {
  return XXH3_64bits_withSeed(data, size, seed);
}

std::string hex(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

std::string text_hash(const std::string& text) { return hex(hash_bytes(text.data(), text.size())); }

struct StreamHash::State {
  XXH3_state_t* xxh = XXH3_createState();
  ~State() { XXH3_freeState(xxh); }
};

StreamHash::StreamHash() : state_(std::make_unique<State>()) {
  if (state_->xxh == nullptr || XXH3_64bits_reset(state_->xxh) != XXH_OK)
    throw std::runtime_error("hash: out of memory");
}

StreamHash::~StreamHash() = default;

void StreamHash::add(const void* data, std::size_t size) { XXH3_64bits_update(state_->xxh, data, size); }

std::uint64_t StreamHash::value() const { return XXH3_64bits_digest(state_->xxh); }

std::string file_hash(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read (no such file or no permission)");
  StreamHash hash;
  // Streamed: inputs (a consolidation with many states) may be large.
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > 0) hash.add(block.data(), got);
  }
  if (in.bad()) throw InputError(path + ": read error while hashing");
  return hex(hash.value());
}

}  // namespace triax::core
