#pragma once
// The contact point-set network (thesis §5.2.1, Algorithm 5.1).
//
// One method covers all four contact types: take the separating plane from the
// separating axis test, collect each object's vertices within the contact
// tolerance of that plane, project them into the plane, and intersect the two
// convex features in 2D. The result is a polygon (face-face), a segment
// (edge-face), or a point (vertex-face, or edge-edge when two edges cross).
// Vertex-vertex and vertex-edge touches are unstable and ignored, as in the thesis.
#include <unpile/scene/scene.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace unpile {

enum class ContactType { kFaceFace, kEdgeFace, kVertexFace, kEdgeEdge };
std::string toString(ContactType type);

struct ContactOptions {
  // Objects touch when their gap or penetration is at most this (m): physics-
  // settled and refined scenes are never exact.
  double tolerance = 0.005;
  // Pairs apart by up to this gap (m) touch as well when it exceeds `tolerance`:
  // the automatic friction model's contact band (SupportOptions::contact_band).
  // It decides only which pairs touch; each side's face or feature is still its
  // vertices within `tolerance` of its extreme plane, so that a box tilted onto
  // an edge keeps an edge contact however wide the band.
  double band = 0.0;
  // The largest gap at which two objects touch.
  double touchingGap() const { return std::max(tolerance, band); }
};

struct Contact {
  int a = 0, b = 0;  // object indices: a < b, except that a static object is always b
  std::string a_id, b_id;
  ContactType type = ContactType::kFaceFace;
  Vec3 normal = Vec3::UnitZ();  // unit normal of the separating plane, from b towards a
  Vec3List points;              // region vertices in the plane: polygon (CCW about normal), segment or point
  double gap = 0.0;             // signed: > 0 apart, < 0 inter-penetrating (m)
};

// Every contact between objects of the scene (a compound gives one per touching
// part pair). Pairs of static objects are skipped. Deterministic order.
std::vector<Contact> findContacts(const Scene& scene, const ContactOptions& options = {});

// The same for the pairs with at least one object flagged in `of` (indexed by object).
std::vector<Contact> findContactsOf(const Scene& scene, const std::vector<char>& of, const ContactOptions& options);

// The contact between two posed convex hulls, if they touch within tolerance;
// `a`/`b` and their ids are left unset for the caller to fill. Symmetric:
// (B, A) gives the same contact with the normal reversed (the very same one
// for two identical hulls at one pose, which have no side to point from).
std::optional<Contact> contactBetween(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                                      const Isometry3& X_WB, const ContactOptions& options = {});

}  // namespace unpile
