// A cache of a pure function of expressions. GiNaC's normal() and factor() compute gcds, and the
// passes ask for the same entries again and again (every ordering of a per-entry search, every
// candidate of a search, every row of compare): belcastro_generic's compare spent 11% of its time
// in factor() and 10% in normal forms of its 18 entries. Keyed by the expression (its hash and
// is_equal); at most `capacity` values are kept (then no more are added). The cache never changes a
// value, so it is no state a result depends on; a forked worker starts with its parent's.
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <mutex>
#include <unordered_map>

namespace lfrc::cas {

template <class Value>
class ExpressionMemo {
public:
    explicit ExpressionMemo(std::size_t capacity) : capacity_(capacity) {}

    // The value for `key`: cached, or compute() (a throw caches nothing).
    template <class Compute>
    Value get(const GiNaC::ex& key, Compute&& compute) {
        {
            const std::lock_guard<std::mutex> guard(lock_);
            if (const auto it = values_.find(key); it != values_.end()) return it->second;
        }
        Value value = compute();
        const std::lock_guard<std::mutex> guard(lock_);
        if (values_.size() < capacity_) values_.emplace(key, value);
        return value;
    }

private:
    std::size_t capacity_;
    std::mutex lock_;
    std::unordered_map<GiNaC::ex, Value, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> values_;
};

}  // namespace lfrc::cas
