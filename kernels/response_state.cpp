#include "response_state.hpp"

namespace gp {

std::vector<bool> ResponseState::active() const {
  std::vector<bool> out(network.rattler.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = !network.rattler[i];
  return out;
}

ResponseState response_state(const Packing& relaxed) {
  ResponseState s{NeighbourList(contact_list_skin), {}};
  s.nlist.build(relaxed);
  s.network = contact_network(relaxed, s.nlist);
  return s;
}

}  // namespace gp
