// RAII ownership of ODE objects (issue 5). ODE's library-wide state is initialised once per process
// (dInitODE2) and never closed, so worlds can be created and destroyed freely on one thread.
//
// Thread-safety: ODE's random generator (used by QuickStep's constraint reordering) is process
// global; a World must be stepped from one thread, and two Worlds must not step concurrently if
// their results are to stay reproducible.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <type_traits>

namespace grounded::sim {

// Idempotent; safe to call from any World constructor.
void ensure_ode_initialised();

struct WorldDeleter { void operator()(dxWorld* w) const { dWorldDestroy(w); } };
struct SpaceDeleter { void operator()(dxSpace* s) const { dSpaceDestroy(s); } };
struct JointGroupDeleter { void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); } };
struct BodyDeleter { void operator()(dxBody* b) const { dBodyDestroy(b); } };
struct GeomDeleter { void operator()(dxGeom* g) const { dGeomDestroy(g); } };
struct JointDeleter { void operator()(dxJoint* j) const { dJointDestroy(j); } };

using WorldPtr = std::unique_ptr<dxWorld, WorldDeleter>;
using SpacePtr = std::unique_ptr<dxSpace, SpaceDeleter>;
using JointGroupPtr = std::unique_ptr<dxJointGroup, JointGroupDeleter>;
using BodyPtr = std::unique_ptr<dxBody, BodyDeleter>;
using GeomPtr = std::unique_ptr<dxGeom, GeomDeleter>;
using JointPtr = std::unique_ptr<dxJoint, JointDeleter>;

}  // namespace grounded::sim
