// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongImageCompositing.h
 * \brief Phong Software Image under MPI without gathering: each rank draws its own piece, and
 *        the ranks' framebuffers are depth-composited onto rank 0 by VTK's vtkTreeCompositer.
 *
 * Private to PhongShading::Rendering (not installed). The depth of every rank must mean the
 * same: the camera's clipping range is taken from the bounds of all pieces (GlobalBounds)
 * before anyone draws. The colour planes (HDR float RGB and the display's RGBA bytes) are
 * composited with the same depths in the same order, so they pick the same rank at every
 * pixel; at equal depths the lower rank's pixel is kept, so the result does not depend on the
 * compositer's timing.
 */
#ifndef vtkPhongImageCompositing_h
#define vtkPhongImageCompositing_h

class vtkMultiProcessController;

namespace phong
{
namespace raster
{
struct Framebuffer;
}
namespace pass
{
/// Whether this build has VTK's compositers (VTK::RenderingParallel); without them Phong
/// Software Image gathers the pieces on rank 0 instead.
bool CanCompositeImages();

/// `bounds` (xmin, xmax, ymin, ymax, zmin, zmax; xmin > xmax for none) made the bounds of every
/// rank's. Collective.
void GlobalBounds(vtkMultiProcessController* controller, double bounds[6]);

/// Composites every rank's `fb` (colour, bytes and depth) onto rank 0's; the other ranks' are
/// left as they were. Collective; needs CanCompositeImages().
void CompositeOnFirstRank(vtkMultiProcessController* controller, raster::Framebuffer& fb);
} // namespace pass
} // namespace phong

#endif
