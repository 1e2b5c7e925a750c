#pragma once
// Reading a file the user named (a job, a scenario, a gains file, a checkpoint) without
// letting it hang, crash or exhaust the tool: only a regular file of at most kMaxInputBytes
// is read. A FIFO with no writer would block forever, /dev/zero would be read until memory
// runs out, and a directory reads as nothing, which would be reported as "file is empty".
// Every refusal is an InputError naming the path and what it is (docs/hardening.md).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ladrc::config {

// 16 MiB: the largest shipped file is 20 kB, and a checkpoint of the paper job about 2 MB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

// The file's bytes; throws InputError naming `path` when it is missing, unreadable, not a
// regular file (directory, FIFO, device, socket) or larger than kMaxInputBytes.
std::string read_input_file(const std::string& path);
// The same, but nullopt when nothing exists at `path`.
std::optional<std::string> read_input_file_if_exists(const std::string& path);

// FNV-1a 64 of the bytes: how a checkpoint recognises the inputs it was written from and its
// own content. Not a defence against someone who recomputes it; it catches edits and damage.
std::uint64_t fnv1a64(std::string_view bytes);
// 16 lower-case hex digits, the form checkpoints store (a JSON number above 2^53 would not
// survive every reader).
std::string hash_hex(std::uint64_t hash);

// What a stat mode names, for messages: "a directory", "a FIFO", "a regular file", ...
// (inputs and outputs name what they refuse in the same words).
std::string file_type_name(unsigned mode);

// Is `text` valid UTF-8? A file name that is not cannot be written into a JSON output.
bool valid_utf8(std::string_view text);

}  // namespace ladrc::config
