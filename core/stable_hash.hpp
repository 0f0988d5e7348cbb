#pragma once
// A hash that files may hold: 64-bit FNV-1a (Fowler, Noll, Vo; offset basis 0xcbf29ce484222325, prime
// 0x100000001b3) over bytes. Unlike std::hash it is the same on every build, compiler and machine, so a value
// written today still matches tomorrow. Not for security: anyone can make two inputs collide on purpose.
#include <cstdint>
#include <string>
#include <string_view>

namespace porter {

/// FNV-1a, 64 bits, over the bytes of `bytes`.
std::uint64_t stableHash64(std::string_view bytes);

/// stableHash64 as 16 lower-case hex digits, most significant first ("cbf29ce484222325" for no bytes).
std::string stableHashHex(std::string_view bytes);

}  // namespace porter
