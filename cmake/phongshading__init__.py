"""PhongShading: Phong lighting filters and rendering for VTK (wrapped C++ classes)."""
from .phongshadingFilters import *  # noqa: F401,F403
from .phongshadingRendering import *  # noqa: F401,F403
