// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_PARAMETERIZATION_H
#define MSSEG_PARAMETERIZATION_H

namespace msseg {

/// \ingroup PkgMSSegAtlas
/// How `parameterize_charts()` flattens each chart (named parameter `parameterization`).
enum class Parameterization {
  lscm, ///< least squares conformal maps, free boundary (Levy et al. 2002)
  arap  ///< as-rigid-as-possible (Liu et al. 2008), started from LSCM
};

} // namespace msseg

#endif
