// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DisjointSets.h
 * @brief Disjoint sets (union-find with path halving) over the indices [0, size): the connected
 *        components of meshes, boundaries and skeleton graphs.
 */
#ifndef MeshSkeleton_DisjointSets_h
#define MeshSkeleton_DisjointSets_h

#include <algorithm>
#include <numeric>
#include <vector>

namespace meshskeleton
{

template <typename Index = int>
class DisjointSets
{
public:
  explicit DisjointSets(Index size)
    : Parent(static_cast<std::size_t>(size))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
  }

  /// The representative of the set of `element`: the smallest index of the set.
  Index Find(Index element)
  {
    while (this->Parent[element] != element)
    {
      this->Parent[element] = this->Parent[this->Parent[element]];
      element = this->Parent[element];
    }
    return element;
  }

  /// Joins the sets of `a` and `b`, keeping the smaller root (earlier elements represent their
  /// sets, which keeps numberings stable); false when they were joined already.
  bool Union(Index a, Index b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<Index> Parent;
};

} // namespace meshskeleton

#endif
