#pragma once
// Physical constants in cgs units. One place, each with its source.
namespace psph::constants {

inline constexpr double pi = 3.14159265358979323846;

// CODATA 2018 (Tiesinga et al. 2021, Rev. Mod. Phys. 93, 025010).
inline constexpr double proton_mass_g = 1.67262192369e-24;
inline constexpr double boltzmann_erg_per_K = 1.380649e-16;  // exact since the 2019 SI
inline constexpr double gravitational_constant_cgs = 6.67430e-8;

// IAU 2012 Resolution B2 (astronomical unit, exact) and IAU 2015 Resolution B2 (parsec definition).
inline constexpr double astronomical_unit_cm = 1.495978707e13;
inline constexpr double parsec_cm = 3.0856775814913673e18;  // 648000/pi au
inline constexpr double kiloparsec_cm = 1.0e3 * parsec_cm;

// Nominal solar mass from IAU 2015 Resolution B3 (GM_sun) / CODATA 2018 G, as used by yt and
// astropy: 1.98841586e33 g. Using the same value lets yt read snapshots without a 3e-6 mismatch.
inline constexpr double solar_mass_g = 1.98841586e33;

inline constexpr double year_s = 3.15576e7;  // Julian year, 365.25 d (IAU)
inline constexpr double megayear_s = 1.0e6 * year_s;
inline constexpr double km_cm = 1.0e5;

}  // namespace psph::constants
