#pragma once
// The open list of a bi-objective label search (BOA*, and the label-setting it is measured
// against): labels leave by their bound f = (f_V, f_U) in lexicographic order, ties going to
// the label made first, so the order is deterministic.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace privmap::batch {

struct OpenLabel {
  double fv, fu;        ///< the label's bound f = g + h per objective
  std::uint32_t label;  ///< its index in the search's label table
};

/// A binary min-heap on (f_V, f_U, label), reused across searches (clear keeps its capacity).
class LabelQueue {
 public:
  bool empty() const noexcept { return heap_.empty(); }
  void clear() noexcept { heap_.clear(); }
  void push(const OpenLabel& entry) {
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  }
  OpenLabel pop() {
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    const OpenLabel top = heap_.back();
    heap_.pop_back();
    return top;
  }

 private:
  /// A function object, so the heap's comparisons inline.
  struct Later {
    bool operator()(const OpenLabel& a, const OpenLabel& b) const noexcept {
      return a.fv != b.fv ? a.fv > b.fv : a.fu != b.fu ? a.fu > b.fu : a.label > b.label;
    }
  };
  std::vector<OpenLabel> heap_;
};

}  // namespace privmap::batch
