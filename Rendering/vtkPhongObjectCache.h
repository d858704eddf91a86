// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongObjectCache.h
 * \brief Values cached per VTK object that live no longer than their object, least recently
 *        used first out.
 *
 * Private to PhongShading::Rendering (not installed). Each entry holds a vtkWeakPointer to its
 * key: VTK clears it when the object is destroyed, so an entry whose object died is found
 * stale (and rebuilt) even when a new object has since been allocated at the same address,
 * and PruneDead() frees such entries (the pass calls it at the start of every frame). Each
 * entry also carries the frame it was last used in, so that a byte budget can evict the least
 * recently used entries that the current frame does not use.
 */
#ifndef vtkPhongObjectCache_h
#define vtkPhongObjectCache_h

#include "vtkWeakPointer.h"

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>

namespace phong
{
namespace pass
{
/// `Value` provides `std::size_t Bytes() const` (what it holds on the heap, roughly).
template <class Key, class Value>
class ObjectCache
{
public:
  struct Entry
  {
    vtkWeakPointer<Key> Object;
    std::uint64_t LastUsed = 0;
    Value Data;
  };

  /// The value of `object`, marked used at `frame`. `fresh` is true when it was just made
  /// (default-constructed): there was none, or the one found belonged to a destroyed object
  /// that had the same address.
  Value& Get(Key* object, std::uint64_t frame, bool& fresh)
  {
    auto it = this->Entries.find(object);
    fresh = it == this->Entries.end() || it->second.Object.GetPointer() != object;
    if (fresh && it != this->Entries.end())
    {
      this->Entries.erase(it); // the dead object's entry: never reused for the new one
      it = this->Entries.end();
    }
    if (it == this->Entries.end())
    {
      it = this->Entries.emplace(object, Entry()).first;
      it->second.Object = object;
    }
    it->second.LastUsed = frame;
    return it->second.Data;
  }

  /// Frees the entries whose object was destroyed; returns how many.
  std::size_t PruneDead()
  {
    std::size_t n = 0;
    for (auto it = this->Entries.begin(); it != this->Entries.end();)
    {
      const bool dead = it->second.Object.GetPointer() == nullptr;
      it = dead ? this->Entries.erase(it) : std::next(it);
      n += dead;
    }
    return n;
  }

  /// The frame the least recently used entry not used at `frame` was last used in, or
  /// `frame` when every entry was used at `frame` (nothing to evict).
  std::uint64_t OldestUse(std::uint64_t frame) const
  {
    std::uint64_t oldest = frame;
    for (const auto& kv : this->Entries)
    {
      oldest = kv.second.LastUsed < oldest ? kv.second.LastUsed : oldest;
    }
    return oldest;
  }

  /// Evicts the least recently used entry not used at `frame`; returns the bytes it held (0:
  /// nothing to evict).
  std::size_t EvictOldest(std::uint64_t frame)
  {
    auto victim = this->Entries.end();
    for (auto it = this->Entries.begin(); it != this->Entries.end(); ++it)
    {
      if (it->second.LastUsed < frame &&
        (victim == this->Entries.end() || it->second.LastUsed < victim->second.LastUsed))
      {
        victim = it;
      }
    }
    if (victim == this->Entries.end())
    {
      return 0;
    }
    const std::size_t bytes = victim->second.Data.Bytes() + sizeof(Entry);
    this->Entries.erase(victim);
    return bytes;
  }

  std::size_t Bytes() const
  {
    std::size_t n = 0;
    for (const auto& kv : this->Entries)
    {
      n += kv.second.Data.Bytes() + sizeof(Entry);
    }
    return n;
  }
  std::size_t Size() const { return this->Entries.size(); }
  void Clear() { this->Entries.clear(); }

private:
  std::map<Key*, Entry> Entries;
};

} // namespace pass
} // namespace phong

#endif
