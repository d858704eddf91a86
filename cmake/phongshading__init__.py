# SPDX-License-Identifier: BSD-3-Clause
"""PhongShading: Phong lighting filters and rendering for VTK (wrapped C++ classes)."""
import sys as _sys

from .phongshadingFilters import *  # noqa: F401,F403
from .phongshadingRendering import *  # noqa: F401,F403

# Under pvpython / pvbatch (ParaView's Python already imported, and the package built with
# ParaView): the Software Phong view's class, so that view.GetClientSideObject() is a
# vtkPhongSoftwareRenderView and GetSoftwarePass() gives its pass.
if "paraview" in _sys.modules:
    try:
        from .phongshadingParaViewView import *  # noqa: F401,F403
    except ImportError as _error:
        if "phongshadingParaViewView" not in str(_error):
            raise  # built with it, but it does not load: say why
