#pragma once
// Config keys carry their unit in the name (*_kpa, *_mpa, *_mm); artifacts
// and the engine work in SI. These are the factors between the two.
namespace triax::io {

inline constexpr double pa_per_kpa = 1.0e3;
inline constexpr double pa_per_mpa = 1.0e6;
inline constexpr double m_per_mm = 1.0e-3;

}  // namespace triax::io
