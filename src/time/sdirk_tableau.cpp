#include "rotorsim/time/sdirk_tableau.hpp"

namespace rotorsim {

namespace {

SdirkTableau finish(SdirkTableau t) {
  for (int i = 0; i < t.stages; ++i) {
    double s = 0.0;
    for (int j = 0; j <= i; ++j) s += t.a[i][j];
    t.c[i] = s;
  }
  return t;
}

// Alexander (1977), Theorem 5: a_21 = (1 − γ)/2, b_1 = −(6γ² − 16γ + 1)/4, b_2 = (6γ² − 20γ + 5)/4, b_3 = γ.
SdirkTableau alexander3() {
  SdirkTableau t;
  t.name = "sdirk3";
  t.stages = 3;
  t.order = 3;
  t.stage_order = 1;
  const double g = 0.43586652150845899941601945;
  t.gamma = g;
  t.a[0] = {g};
  t.a[1] = {(1.0 - g) / 2.0, g};
  t.a[2] = {-(6.0 * g * g - 16.0 * g + 1.0) / 4.0, (6.0 * g * g - 20.0 * g + 5.0) / 4.0, g};
  t.starter = SdirkScheme::Sdirk3;
  return finish(t);
}

// Kennedy & Carpenter (2003), Table of ARK3(2)4L[2]SA, implicit (ESDIRK) coefficients.
SdirkTableau kennedyCarpenter3() {
  SdirkTableau t;
  t.name = "esdirk3";
  t.stages = 4;
  t.explicit_first = true;
  t.order = 3;
  t.stage_order = 2;
  const double g = 1767732205903.0 / 4055673282236.0;
  t.gamma = g;
  t.a[0] = {0.0};
  t.a[1] = {g, g};
  t.a[2] = {2746238789719.0 / 10658868560708.0, -640167445237.0 / 6845629431997.0, g};
  t.a[3] = {1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
            11266239266428.0 / 11593286722821.0, g};
  t.starter = SdirkScheme::Sdirk3;
  return finish(t);
}

// Hairer & Wanner II, Table 6.5 (the L-stable SDIRK of order 4, γ = 1/4).
SdirkTableau hairerWanner4() {
  SdirkTableau t;
  t.name = "sdirk4";
  t.stages = 5;
  t.order = 4;
  t.stage_order = 1;
  const double g = 0.25;
  t.gamma = g;
  t.a[0] = {g};
  t.a[1] = {1.0 / 2.0, g};
  t.a[2] = {17.0 / 50.0, -1.0 / 25.0, g};
  t.a[3] = {371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, g};
  t.a[4] = {25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, g};
  t.starter = SdirkScheme::Sdirk4;
  return finish(t);
}

// Kennedy & Carpenter (2003), Table of ARK4(3)6L[2]SA, implicit (ESDIRK) coefficients.
SdirkTableau kennedyCarpenter4() {
  SdirkTableau t;
  t.name = "esdirk4";
  t.stages = 6;
  t.explicit_first = true;
  t.order = 4;
  t.stage_order = 2;
  const double g = 0.25;
  t.gamma = g;
  t.a[0] = {0.0};
  t.a[1] = {g, g};
  t.a[2] = {8611.0 / 62500.0, -1743.0 / 31250.0, g};
  t.a[3] = {5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, g};
  t.a[4] = {15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0,
            2285395.0 / 8070912.0, g};
  t.a[5] = {82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, g};
  t.starter = SdirkScheme::Sdirk4;
  return finish(t);
}

}  // namespace

const SdirkTableau& sdirkTableau(SdirkScheme s) {
  static const SdirkTableau t3 = alexander3(), e3 = kennedyCarpenter3(), t4 = hairerWanner4(),
                            e4 = kennedyCarpenter4();
  switch (s) {
    case SdirkScheme::Sdirk3: return t3;
    case SdirkScheme::Esdirk3: return e3;
    case SdirkScheme::Sdirk4: return t4;
    case SdirkScheme::Esdirk4: break;
  }
  return e4;
}

}  // namespace rotorsim
