#pragma once
// The evaluation criteria of thesis §5.5.4 for one incomplete set of detected
// objects (a test configuration I_m,j) and the decision makers compared there.
#include <unpile/core/random.hpp>

#include <vector>

namespace unpile {

// AEI of eq. 5.29: the mean binary entropy of the pairs' probabilities, in bits
// (log base 2, so 1 is the most uncertain); 0 for no pairs.
double averageEntropy(const std::vector<double>& p);

// BER of eq. 5.30 at the threshold 0.5: the mean over the two labels of the
// fraction of that label's pairs predicted wrongly. A label absent from `labels`
// has no fraction, and the mean is over the present one; 0 for no pairs.
double balancedErrorRate(const std::vector<double>& p, const std::vector<int>& labels);

// The success rate (§5.5.1): the fraction of pairs predicted right at 0.5.
double successRate(const std::vector<double>& p, const std::vector<int>& labels);

// MSE(cost) of eq. 5.28: the mean of (DMC_j - MPC_j)^2; 0 for no sets.
double costMeanSquaredError(const std::vector<int>& chosen_cost, const std::vector<int>& least_cost);

// The random DM: each object alike.
int randomChoice(int objects, Random& random);
// The heuristic DM of §5.5.4: the object of highest centre of mass (the first of equal ones).
int highestChoice(const std::vector<double>& heights);

}  // namespace unpile
