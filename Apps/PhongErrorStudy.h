// Error against cost of flat, Gouraud and Phong shading on spheres, against the analytic sphere.
#pragma once

#include <ostream>
#include <string>
#include <vector>

struct ErrorStudyRow
{
  int Triangles = 0;
  std::string Mode;        ///< Flat, Gouraud, Phong
  long Evaluations = 0;    ///< lighting evaluations the mode needs for this mesh
  double RelightMs = 0;    ///< time to relight (normals cached; Phong: its per-sample evaluations)
  double RmsError = 0;     ///< area-weighted RMS of |I − I_true| over the surface samples
  double MaxError = 0;     ///< largest |I − I_true| over the samples (max over RGB)
};

/// For each sphere resolution, shades a unit sphere with the three methods and measures them on
/// 16 equal-area samples per triangle against the analytic sphere's intensity at the sample's
/// radial projection (true position, true normal).
std::vector<ErrorStudyRow> RunErrorStudy(const std::vector<int>& phiResolutions);

/// Prints the rows as an aligned table and as CSV.
void PrintErrorTable(const std::vector<ErrorStudyRow>& rows, std::ostream& table, std::ostream* csv);
