#pragma once
//! Aerodynamic coefficients from a DAVE-ML model (io/daveml.hpp) with the AIAA S-119 standard
//! variable names, for the rigid-body vehicle (`aerodynamics: {daveml: FILE}`).
//!
//! Inputs it sets where the model declares them (converted to the model's units: ft_s, m_s,
//! deg, rad, rad_s, deg_s): trueAirspeed, angleOfAttack, angleOfSideslip,
//! bodyAngularRate_Roll/_Pitch/_Yaw (NED body axes: p, q, r), elevatorDeflection,
//! aileronDeflection, rudderDeflection.
//! Outputs it reads (missing ones are 0): aeroBodyForceCoefficient_X/_Y/_Z (NED body axes) or
//! totalCoefficientOfDrag/_OfLift (drag along -V, lift normal to V in the stability x-z plane)
//! with aeroBodyForceCoefficient_Y; aeroBodyMomentCoefficient_Roll/_Pitch/_Yaw.
//! Reference area/span/chord: referenceWingArea, referenceWingSpan, referenceWingChord in the
//! file (ft2/m2, ft/m), unless the vehicle file gives them.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "fdyn/io/daveml.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

class DavemlAero {
 public:
  //! `overrides`: variables held at a value (file units), e.g. {"CD": 0}. Throws InputError.
  DavemlAero(const std::filesystem::path& file, const std::map<std::string, double>& overrides);
  //! Force and moment coefficients for the air velocity v_air_b [m/s], body rates omega_b
  //! [rad/s] (GOST body axes) and controls delta_e/a/r [rad] (GOST signs as the vehicle's
  //! inputs): returns (C_X, C_Y, C_Z) and (m_x, m_y, m_z) in GOST body axes (moments about the
  //! reference point, normalised by S l for roll/yaw and S b_A for pitch).
  void coefficients(const Vec3& v_air_b, const Vec3& omega_b, double delta_e, double delta_a, double delta_r,
                    Vec3& C_force_b, Vec3& C_moment_b) const;
  double area() const { return area_; }    //!< [m^2], 0 if the file has none
  double span() const { return span_; }    //!< [m]
  double chord() const { return chord_; }  //!< [m]

 private:
  DavemlModel m_;
  struct In {
    int var = -1;
    double scale = 1.0;  // SI -> file units
  };
  In V_, alpha_, beta_, p_, q_, r_, de_, da_, dr_;
  int cx_ = -1, cy_ = -1, cz_ = -1, cd_ = -1, cl_ = -1, croll_ = -1, cpitch_ = -1, cyaw_ = -1;
  std::vector<std::pair<int, double>> held_;
  double area_ = 0.0, span_ = 0.0, chord_ = 0.0;
};

}  // namespace fdyn
