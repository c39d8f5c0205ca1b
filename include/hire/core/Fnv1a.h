#ifndef HIRE_CORE_FNV1A_H
#define HIRE_CORE_FNV1A_H

#include <cstdint>
#include <string_view>

namespace hire
{
    /// 64-bit FNV-1a: a fingerprint for cache keys and file identities, not a cryptographic
    /// hash. mix() takes one step per value (a byte, or a whole word as a key of indices).
    class Fnv1a
    {
    public:
        void mix(std::uint64_t value) { hash_ = (hash_ ^ value) * kPrime; }
        void mixBytes(std::string_view bytes)
        {
            for (const unsigned char c : bytes)
                mix(c);
        }
        std::uint64_t value() const { return hash_; }

    private:
        static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
        static constexpr std::uint64_t kPrime = 1099511628211ull;
        std::uint64_t hash_{kOffsetBasis};
    };
}  // namespace hire

#endif
