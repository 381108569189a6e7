// Arithmetic modulo a prime below 2^62: exact ranks of large rational matrices without the
// growth of rational numbers. For a matrix over Q whose entries are p-integral,
// rank mod p <= rank over Q, with equality unless p divides every maximal nonzero minor.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace lfrc::cas {

class PrimeField {
public:
    explicit PrimeField(std::uint64_t prime) : p_(prime) {}
    std::uint64_t prime() const { return p_; }
    std::uint64_t add(std::uint64_t a, std::uint64_t b) const { return (a + b) % p_; }
    std::uint64_t sub(std::uint64_t a, std::uint64_t b) const { return (a + p_ - b) % p_; }
    std::uint64_t mul(std::uint64_t a, std::uint64_t b) const {
        return static_cast<std::uint64_t>(static_cast<unsigned __int128>(a) * b % p_);
    }
    std::uint64_t inverse(std::uint64_t a) const;  // a != 0
    // The rational modulo p; empty when p divides its denominator.
    std::optional<std::uint64_t> of(const GiNaC::numeric& rational) const;

private:
    std::uint64_t p_;
};

// The k-th prime below 2^62 (k = 0, 1, ...), found by a deterministic Miller-Rabin test.
std::uint64_t largePrime(int k);

// Rank of a dense row-major matrix modulo the field's prime (Gaussian elimination).
long rankModulo(std::vector<std::uint64_t> entries, std::size_t rows, std::size_t cols, const PrimeField& field);

}  // namespace lfrc::cas
