#include "lfrc/cas/modular.hpp"

namespace lfrc::cas {

std::uint64_t PrimeField::inverse(std::uint64_t a) const {
    // Fermat: a^(p-2).
    std::uint64_t result = 1, base = a % p_, e = p_ - 2;
    for (; e > 0; e >>= 1) {
        if (e & 1) result = mul(result, base);
        base = mul(base, base);
    }
    return result;
}

std::optional<std::uint64_t> PrimeField::of(const GiNaC::numeric& rational) const {
    const GiNaC::numeric modulus(std::to_string(p_).c_str());
    const auto reduce = [&](const GiNaC::numeric& integer) {
        return static_cast<std::uint64_t>(GiNaC::mod(integer, modulus).to_long());  // in [0, p), fits a long
    };
    const std::uint64_t denominator = reduce(rational.denom());
    if (denominator == 0) return std::nullopt;
    return mul(reduce(rational.numer()), inverse(denominator));
}

namespace {
bool isPrime(std::uint64_t n) {
    if (n < 4) return n >= 2;
    if (n % 2 == 0) return false;
    std::uint64_t d = n - 1;
    int s = 0;
    for (; d % 2 == 0; d /= 2) ++s;
    const PrimeField f(n);
    // These bases decide primality for every 64-bit n.
    for (std::uint64_t a : {2ULL, 3ULL, 5ULL, 7ULL, 11ULL, 13ULL, 17ULL, 19ULL, 23ULL, 29ULL, 31ULL, 37ULL}) {
        std::uint64_t x = 1, base = a % n, e = d;
        for (; e > 0; e >>= 1) {
            if (e & 1) x = f.mul(x, base);
            base = f.mul(base, base);
        }
        if (x == 1 || x == n - 1) continue;
        bool composite = true;
        for (int r = 1; r < s && composite; ++r) {
            x = f.mul(x, x);
            composite = x != n - 1;
        }
        if (composite) return false;
    }
    return true;
}
}  // namespace

std::uint64_t largePrime(int k) {
    std::uint64_t n = (1ULL << 62) - 1;
    for (int found = -1;; n -= 2)
        if (isPrime(n) && ++found == k) return n;
}

long rankModulo(std::vector<std::uint64_t> a, std::size_t rows, std::size_t cols, const PrimeField& field) {
    long rank = 0;
    for (std::size_t c = 0; c < cols && static_cast<std::size_t>(rank) < rows; ++c) {
        std::size_t pivot = rank;
        while (pivot < rows && a[pivot * cols + c] == 0) ++pivot;
        if (pivot == rows) continue;
        for (std::size_t j = 0; j < cols; ++j) std::swap(a[pivot * cols + j], a[rank * cols + j]);
        const std::uint64_t inv = field.inverse(a[rank * cols + c]);
        for (std::size_t r = rank + 1; r < rows; ++r) {
            const std::uint64_t factor = field.mul(a[r * cols + c], inv);
            if (factor == 0) continue;
            for (std::size_t j = c; j < cols; ++j)
                a[r * cols + j] = field.sub(a[r * cols + j], field.mul(factor, a[rank * cols + j]));
        }
        ++rank;
    }
    return rank;
}

}  // namespace lfrc::cas
