// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Classes of faces (charts, patches, modes) numbered by their lowest face: the class of face 0
// is 0, the next class to appear 1, and so on, so that the numbers depend on the faces alone,
// not on how the classes were found.
#ifndef MSSEG_INTERNAL_RENUMBER_BY_LOWEST_FACE_H
#define MSSEG_INTERNAL_RENUMBER_BY_LOWEST_FACE_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace msseg {
namespace internal {

/// The number of each class in [0, classes), by lowest face.
struct Lowest_face_numbering {
  static constexpr std::uint32_t none = ~std::uint32_t(0); ///< a class no face is in
  std::vector<std::uint32_t> number;                       ///< per class
  std::uint32_t count = 0;                                 ///< the classes some face is in
};

/// numbers the classes of faces 0 to `faces` - 1, face f being in class `class_of(f)`; a face
/// whose `class_of` is `classes` or more is in none.
template <class ClassOf>
Lowest_face_numbering number_by_lowest_face(std::size_t faces, std::size_t classes,
                                            ClassOf class_of) {
  Lowest_face_numbering n;
  n.number.assign(classes, Lowest_face_numbering::none);
  for (std::size_t f = 0; f < faces; ++f) {
    const std::size_t c = std::size_t(class_of(f));
    if (c < classes && n.number[c] == Lowest_face_numbering::none)
      n.number[c] = n.count++;
  }
  return n;
}

/// renumbers `label` (one per face) by lowest face, `root(l)` being the class of label `l` (a
/// union-find's root); a label whose class is `classes` or more keeps its value. Returns the
/// number of classes.
template <class Label, class Root>
std::size_t renumber_by_lowest_face(std::vector<Label> &label, std::size_t classes, Root root) {
  const Lowest_face_numbering n =
      number_by_lowest_face(label.size(), classes, [&](std::size_t f) { return root(label[f]); });
  for (Label &l : label) {
    const std::size_t c = std::size_t(root(l));
    if (c < classes)
      l = Label(n.number[c]);
  }
  return n.count;
}

/// the same, each label its own class.
template <class Label>
std::size_t renumber_by_lowest_face(std::vector<Label> &label, std::size_t classes) {
  return renumber_by_lowest_face(label, classes, [](Label l) { return l; });
}

} // namespace internal
} // namespace msseg

#endif
