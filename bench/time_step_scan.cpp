// How many steps a binary contact needs: head-on impacts at
// contact.impact_speed for every grain and plate contact type, both ends of
// the size spread, restitutions 0.95 to 0.5, at dt = t_c / K for each K
// asked. Prints, per K, the largest error of the restitution (e >= 0.7 and
// e < 0.7 apart) and of the contact time against Hertz's; then, for the
// tangential mode, oblique impacts on the plate (tan of the incidence angle
// 0.1 to 3, the config's friction): the rebound's tangential speed of the
// centre and of the contact point against the same impact at dt / 10, in %
// of the impact speed. run.dt = auto takes K = 20 (sim/config.cpp,
// max_time_step); bench/README.md says why.
//
//   build/bench/time_step_scan [--steps 24,22,20,19,18,17,16,15] [simulate options, e.g. --light.youngs 1e8]
//
// K scales the whole rule: K steps a normal contact and K / 2 a half period
// of the tangential mode, whichever is shorter ("limit"). The rule refuses a
// dt above its own limit at contact.impact_speed, so each K is set up with
// the rule's impact speed lowered by (K / 20)^5 (t_c goes as v^(-1/5)) and
// the impacts are run at the speed given; run.dt is the scan's, not an
// option. Not covered: impacts on the rim (the rule checks its contact time
// too) and oblique grain-grain impacts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "head_on_impact.h"
#include "sim/config.h"
#include "theory/number_text.h"

using namespace drumseg::sim;

namespace {

struct Worst {
  double e_high = 0, e_low = 0, t_c = 0;  // largest |relative error|
  std::string e_high_at, e_low_at;
};

Worst scan(const SimConfig& c, double v) {
  Worst w;
  for (const int end : {-1, 1}) {
    for (const ContactType& k : contact_types(c, end)) {
      SimConfig elastic = c;
      elastic.restitution = elastic.wall_restitution = elastic.plate_restitution = 1.0;
      const double t_hertz = k.hertz_time(v);
      w.t_c = std::max(w.t_c, std::abs(head_on_impact(elastic, k.s, k.r, k.t, k.rt, v).contact_time / t_hertz - 1));
      for (int i = 0; i <= 9; ++i) {
        const double e = 0.95 - 0.05 * i;
        SimConfig ce = c;
        ce.restitution = ce.wall_restitution = ce.plate_restitution = e;
        const double err = std::abs(head_on_impact(ce, k.s, k.r, k.t, k.rt, v).restitution / e - 1);
        double& worst = e >= 0.7 - 1e-9 ? w.e_high : w.e_low;
        std::string& at = e >= 0.7 - 1e-9 ? w.e_high_at : w.e_low_at;
        if (err > worst) {
          worst = err;
          std::ostringstream s;
          s << k.name << " e " << e;
          at = s.str();
        }
      }
    }
  }
  return w;
}

// Largest |rebound - reference| / v over the angles and both species' smallest grains.
ObliqueRebound oblique_scan(const SimConfig& c, double v) {
  SimConfig fine = c;
  fine.dt = c.dt / 10;
  fine.average_every = 1;  // coprime with any number of steps a period
  ObliqueRebound worst{0, 0};
  for (const auto* sp : {&c.light, &c.heavy}) {
    const Species s = sp == &c.light ? kLight : kHeavy;
    const double r = sp->smallest_diameter() / 2;
    for (const double tan_angle : {0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
      const ObliqueRebound a = oblique_plate_impact(c, s, r, v, tan_angle);
      const ObliqueRebound b = oblique_plate_impact(fine, s, r, v, tan_angle);
      worst.centre = std::max(worst.centre, std::abs(a.centre - b.centre));
      worst.contact_point = std::max(worst.contact_point, std::abs(a.contact_point - b.contact_point));
    }
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<double> steps{24, 22, 20, 19, 18, 17, 16, 15};
    std::vector<std::string> rest;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a != "--steps") {
        rest.push_back(a);
        continue;
      }
      if (i + 1 == argc) throw std::invalid_argument("--steps needs a list, e.g. --steps 24,20,16");
      steps.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');) {
        char* end = nullptr;
        const double k = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !(k > 0 && k <= 1000))
          throw std::invalid_argument("--steps = " + item + " is out of range; allowed: numbers in (0, 1000]");
        steps.push_back(k);
      }
    }
    for (const std::string& a : rest)
      if (a == "--run.dt" || a.rfind("--run.dt=", 0) == 0)
        throw std::invalid_argument("--run.dt: set by the scan (t_c / K for each K of --steps); leave it out");
    const SimConfig base = config_from_options(rest);
    const double v = base.impact_speed;
    // Every K's config first, so that a K the rule cannot take stops the scan before its table.
    std::vector<SimConfig> configs;
    for (const double k : steps) {
      std::ostringstream speed;
      speed.precision(17);
      speed << v * std::pow(k / 20.0, 5);
      std::vector<std::string> args = rest;
      args.insert(args.end(), {"--run.dt", "auto", "--contact.impact_speed", speed.str()});
      try {
        configs.push_back(config_from_options(args));  // its impact speed only sets dt; the impacts run at v
        validate(configs.back());
      } catch (const std::exception& e) {
        throw std::invalid_argument("--steps " + drumseg::theory::number_text(k) + ": the rule's impact speed v (K / 20)^5 = " +
                                    speed.str() + " m/s is refused (" + e.what() + ")");
      }
    }
    std::printf("# head-on impacts at %g m/s; largest |error| over light-light, heavy-heavy, light-heavy, light-plate, "
                "heavy-plate, both ends of a diameter spread of %g (light), e = 0.95 ... 0.5; oblique on the plate at "
                "friction %g\n",
                v, base.light.diameter_spread, base.grain_plate_friction());
    std::printf("%6s %11s %-11s %9s %-22s %9s %-22s %9s %10s %10s\n", "K", "dt [s]", "limit", "e>=0.7", "(where)",
                "e<0.7", "(where)", "t_c", "oblique:v_t", "u_t");
    for (size_t n = 0; n < steps.size(); ++n) {
      const double k = steps[n];
      const SimConfig& c = configs[n];
      const TimeStepLimit limit = max_time_step(c);
      const Worst w = scan(c, v);
      const ObliqueRebound o = oblique_scan(c, v);
      std::printf("%6.1f %11.4g %-11s %8.2f%% %-22s %8.2f%% %-22s %8.2f%% %9.2f%% %9.2f%%\n", k, c.dt,
                  limit.tangential ? "tangential" : "normal", 100 * w.e_high, w.e_high_at.c_str(), 100 * w.e_low,
                  w.e_low_at.c_str(), 100 * w.t_c, 100 * o.centre, 100 * o.contact_point);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "time_step_scan: %s\n", e.what());
    return 2;
  }
}
