/* Internal: physical constants and unit conversions (SI inside the library). */
#ifndef PT_CORE_UNITS_H
#define PT_CORE_UNITS_H

#define PT_PI 3.14159265358979323846
#define PT_G0 9.80665 /* standard gravity, m/s^2 (ISO 80000-3) */
#define PT_KMH_PER_MS 3.6
#define PT_RAD_S_PER_RPM (PT_PI / 30.0)
/* the largest mechanical ratio a gear, final drive, coupler or planetary set
 * may have: far beyond any vehicle's (a crawler gear with low range and
 * final drive is below 200), near enough that speeds and torques stay finite */
#define PT_RATIO_MAX 1000.0
/* The largest rotating inertia of any part, kg m^2 (a mining truck's wheel
 * is about 1e3; a car's gearbox input 0.01-0.1). */
#define PT_INERTIA_MAX 1.0e4

static inline double pt__kmh_to_ms(double v) { return v / PT_KMH_PER_MS; }
static inline double pt__ms_to_kmh(double v) { return v * PT_KMH_PER_MS; }
static inline double pt__rpm_to_rad_s(double n) { return n * PT_RAD_S_PER_RPM; }
static inline double pt__rad_s_to_rpm(double w) { return w / PT_RAD_S_PER_RPM; }

#endif
