// PointerSet and PointerMap: hash containers keyed by an object's address, for the passes
// that ask "have I seen this instruction / block / value" once per operand.
//
// Design note
// -----------
// Why not std::unordered_set: each insert there allocates a node and each lookup follows a
// bucket pointer to it, and the IR verifier spent two fifths of its time in them
// (docs/performance.md, "Third round"). Here the keys (and values) sit in one array:
//   * open addressing with linear probing over a power-of-two table, at most half full;
//   * the hash mixes the address (objects of one arena differ only in a few middle bits);
//   * erase shifts the following entries of the run back (no tombstones), so a table that
//     is inserted into and erased from in scopes, as the verifier's visible set is, stays as
//     fast as a fresh one;
//   * nullptr is the empty slot, so it cannot be a key.
// Iteration order is the table's, which depends on addresses: never print from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace cgc {

namespace pointer_table_detail {

inline size_t mix(const void* p) {
    auto x = static_cast<uint64_t>(reinterpret_cast<uintptr_t>(p));
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    return static_cast<size_t>(x);
}

} // namespace pointer_table_detail

// Slot: { const K* key; V value; } or just the key; see PointerSet / PointerMap below.
template <class K, class Slot> class PointerTable {
public:
    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    // Makes room for n keys without growing again.
    void reserve(size_t n) {
        size_t want = 16;
        while (want < 2 * n) want *= 2;
        if (want > slots_.size()) rehash(want);
    }
    void clear() {
        if (size_ == 0) return;
        for (Slot& s : slots_) s = Slot{};
        size_ = 0;
    }
    bool contains(const K* key) const { return findSlot(key) != nullptr; }
    size_t count(const K* key) const { return contains(key) ? 1 : 0; }
    // Removes key; returns whether it was there.
    bool erase(const K* key) {
        if (slots_.empty()) return false;
        const size_t mask = slots_.size() - 1;
        size_t i = pointer_table_detail::mix(key) & mask;
        while (true) {
            if (slots_[i].key == nullptr) return false;
            if (slots_[i].key == key) break;
            i = (i + 1) & mask;
        }
        // Backward shift: move each later entry of the run into the hole if its home slot
        // does not lie (cyclically) between the hole and it.
        size_t hole = i;
        for (size_t j = (i + 1) & mask; slots_[j].key != nullptr; j = (j + 1) & mask) {
            size_t home = pointer_table_detail::mix(slots_[j].key) & mask;
            bool movable = hole <= j ? (home <= hole || home > j) : (home <= hole && home > j);
            if (movable) {
                slots_[hole] = std::move(slots_[j]);
                hole = j;
            }
        }
        slots_[hole] = Slot{};
        --size_;
        return true;
    }

protected:
    const Slot* findSlot(const K* key) const {
        if (slots_.empty()) return nullptr;
        const size_t mask = slots_.size() - 1;
        for (size_t i = pointer_table_detail::mix(key) & mask;; i = (i + 1) & mask) {
            if (slots_[i].key == key) return &slots_[i];
            if (slots_[i].key == nullptr) return nullptr;
        }
    }
    // The slot holding key, or the empty slot it goes into (after growing); `fresh` says which.
    Slot& slotFor(const K* key, bool& fresh) {
        if (2 * (size_ + 1) > slots_.size()) rehash(slots_.empty() ? 16 : 2 * slots_.size());
        const size_t mask = slots_.size() - 1;
        for (size_t i = pointer_table_detail::mix(key) & mask;; i = (i + 1) & mask) {
            if (slots_[i].key == key) {
                fresh = false;
                return slots_[i];
            }
            if (slots_[i].key == nullptr) {
                fresh = true;
                ++size_;
                slots_[i].key = key;
                return slots_[i];
            }
        }
    }

private:
    void rehash(size_t capacity) {
        std::vector<Slot> old(capacity);
        old.swap(slots_);
        const size_t mask = capacity - 1;
        for (Slot& s : old) {
            if (s.key == nullptr) continue;
            size_t i = pointer_table_detail::mix(s.key) & mask;
            while (slots_[i].key != nullptr) i = (i + 1) & mask;
            slots_[i] = std::move(s);
        }
    }

    std::vector<Slot> slots_;
    size_t size_ = 0;
};

template <class K> struct PointerSetSlot { const K* key = nullptr; };

// A set of `const K*`.
template <class K> class PointerSet : public PointerTable<K, PointerSetSlot<K>> {
public:
    // Adds key; returns true when it was not there yet.
    bool insert(const K* key) {
        bool fresh = false;
        this->slotFor(key, fresh);
        return fresh;
    }
};

template <class K, class V> struct PointerMapSlot {
    const K* key = nullptr;
    V value{};
};

// A map from `const K*` to V (V default-constructible).
template <class K, class V> class PointerMap : public PointerTable<K, PointerMapSlot<K, V>> {
public:
    // The value of key, or nullptr.
    const V* find(const K* key) const {
        const PointerMapSlot<K, V>* s = this->findSlot(key);
        return s ? &s->value : nullptr;
    }
    V* findMutable(const K* key) { return const_cast<V*>(find(key)); }
    // Inserts key -> value unless key is there; returns true when it inserted.
    bool emplace(const K* key, V value) {
        bool fresh = false;
        PointerMapSlot<K, V>& s = this->slotFor(key, fresh);
        if (fresh) s.value = std::move(value);
        return fresh;
    }
    V& operator[](const K* key) {
        bool fresh = false;
        return this->slotFor(key, fresh).value;
    }
};

} // namespace cgc
