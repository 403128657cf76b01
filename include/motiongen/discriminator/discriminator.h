// The paper's discriminator (Section 2): per style and per DOF a mean
// spatial-temporal template (Alg. 1, or DBA), crucial joints chosen by
// per-DOF nearest-template accuracy (Alg. 2), and recognition by votes of the
// crucial DOF with "not in the database" (Alg. 3), plus a calibrated
// acceptance rule for open-set rejection. This header includes every part.
#pragma once

#include "motiongen/discriminator/k_medoids.h"
#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/model_io.h"
#include "motiongen/discriminator/packed_templates.h"
#include "motiongen/discriminator/recognizer.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/discriminator/templates.h"
#include "motiongen/discriminator/train.h"
