#include "kernels/response/response_state.hpp"

namespace gp {

std::vector<bool> ResponseState::active() const { return network.non_rattlers(); }

ResponseState response_state(const Packing& relaxed, const ContactLaw& law) {
  ResponseState s{NeighbourList(contact_list_skin), {}};
  s.nlist.build(relaxed);
  s.network = contact_network(relaxed, s.nlist, law);
  return s;
}

}  // namespace gp
