// The tracking objective of physical processing, world frame: link positions, whole-body COM,
// link orientations and angular velocities against the targets; joint torques; frame-to-frame
// variability of torques and contact forces. Adders of the objective table (weighted_term.hpp).
#pragma once
#include "formulation/weighted_term.hpp"

namespace poise::formulation {

void addLinkPosition(const TermSite& site, int t, int link);           // m_l |p - p_ref|^2
void addComPosition(const TermSite& site, int t, int);                 // |c - c_ref|^2
void addLinkOrientation(const TermSite& site, int t, int link);        // m_l (1 - q . q_ref)
void addAngularVelocity(const TermSite& site, int t, int link);        // |w_t+1/2 - w_ref|^2
void addTorque(const TermSite& site, int t, int joint);                // |tau|^2
void addTorqueVariability(const TermSite& site, int t, int joint);     // |tau_t - tau_t-1|^2
void addContactVariability(const TermSite& site, int t, int corner);   // |f_t - f_t-1|^2

}  // namespace poise::formulation
