#pragma once
// Joint positions onto a user's rig. The motion is first fitted onto reactgan's humanoid
// (humanoid_fit.h: its twist rules, turn limit, smoothing and foot contacts all apply);
// each mapped joint of the user's rig then takes the humanoid joint's rotation, carried
// over by the constant rotation between the two rigs' rest frames (bone direction plus
// twist reference: the shoulder line, or the elbow's and knee's bend normal in the
// user's rest pose). Joints the mapping does not name (extra spine joints, clavicles,
// fingers, toes) keep their rest pose relative to their parent. The user's bone lengths
// are kept: it is their character.
#include "retarget/humanoid_fit.h"
#include "retarget/rig_import.h"

namespace reactgan {

// result.rig is the user's rig; rig_to_motion names the SBU joint each rig joint plays
// (-1 for the others); the errors compare the mapped joints' FK with the input.
IkResult retarget_to_rig(const Motion& motion, const UserRig& target,
                         const IkOptions& options = {});

}  // namespace reactgan
