#include "model/train/flops.h"

namespace reactgan {

namespace {
// An LSTM step: four gates of units x (input + units), plus the elementwise cell update.
double lstm_step(double input, double units) {
  return 2.0 * 4.0 * units * (input + units) + 10.0 * units;
}
}  // namespace

double generator_forward_flops(const ModelConfig& c, int frames) {
  const double T = frames, dims = c.joints * 3.0, encoder = 5.0 * c.part_units,
               decoder = c.decoder_units;
  double per_frame = 0;
  if (c.generator == "seq2seq")
    per_frame += lstm_step(dims, encoder);
  else
    per_frame += 5.0 * lstm_step(dims / 5.0, c.part_units);  // 3 joints x 3 coordinates per part
  per_frame += lstm_step(c.decoder_state_dims() + encoder + (c.decoder_sees_a ? dims : 0) +
                             c.noise_dims + c.placement_dims(),
                         decoder);                      // decoder
  per_frame += 2.0 * decoder * c.decoder_state_dims();  // output layer
  double total = per_frame * T;
  if (c.generator == "part_attentive") {
    total += T * 2.0 * encoder * decoder;  // keys: W's encoder half, once per sequence
    total += T * 2.0 * decoder * decoder;  // query: W's decoder half, once per step
    total +=
        T * T * (3.0 * decoder + 2.0 * encoder + 5.0);  // tanh(keys + query) . V, softmax, context
  }
  return total;
}

}  // namespace reactgan
