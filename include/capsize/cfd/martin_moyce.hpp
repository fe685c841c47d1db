// Reference data of the dam-break case (examples/cfd/dambreak-2d.yaml): Martin & Moyce (1952),
// Phil. Trans. R. Soc. Lond. A 244, 312-324, surge front of the n^2 = 2 column (a = 2.25 in):
// Z = x / a against T = t sqrt(2 g / a), their Tables 2 and 6 as reproduced in the CFD
// literature (e.g. Koshizuka & Oka 1996, Nucl. Sci. Eng. 123, 421). Used by the validation
// tests and by `capsize cfd run --plot`.
#pragma once

#include <vector>

namespace capsize::cfd {

inline const std::vector<double> kMartinMoyceT{0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.20,
                                               2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33};
inline const std::vector<double> kMartinMoyceZ{1.11, 1.22, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56,
                                               2.78, 3.00, 3.22, 3.44, 3.67, 3.89, 4.11};

}  // namespace capsize::cfd
