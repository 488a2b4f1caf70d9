#pragma once
// What the CAD import tests share: scratch directories, OCCT's writers and readers, and the comparison of our
// faces with OpenCASCADE's own evaluation (GeomLProp_SLProps on BRep_Tool::Surface of the same face of the same
// file) on a grid and at seeded random points: bounds, point, derivative magnitudes, normal, K, H, k1, k2.
#include "geometry/model/surface_model.h"

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_XYZ.hxx>

#include <glm/vec3.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ab::cad_test {

// An empty directory for the running test.
std::filesystem::path scratch();
std::string writeStep(const TopoDS_Shape& shape, const std::filesystem::path& path);
// mode 1: BRep (faces as entities 510/508); mode 0: trimmed surfaces (entity 144 over 128).
std::string writeIges(const TopoDS_Shape& shape, const std::filesystem::path& path, int mode = 1);
// The faces of the file as OpenCASCADE itself reads them.
std::vector<TopoDS_Face> occtFaces(const std::string& path);
glm::dvec3 vec(const gp_XYZ& v);
// |a - b| within tol of max(|b|, scale).
void expectNear(double a, double b, double scale, const std::string& what, double tol = 1e-9);
// Our face against OCCT's at a grid and random points, relative tolerance `tol` (kHighDegreeTolerance above
// degree 12); returns the number of samples compared.
int compareFace(const ModelFace& ours, const TopoDS_Face& face, const std::string& label, double tol = 1e-9);
// Every face of `model` against the same face of the file read by OCCT; no face skipped.
void compareModel(const SurfaceModel& model, const std::string& path, double tol = 1e-9);
// The value of a model property, or null.
const std::string* property(const SurfaceModel& m, const std::string& key);

}  // namespace ab::cad_test
