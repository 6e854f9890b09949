#include "register_classes.h"

#include "../binding/classdb.h"
#include "drag_projector_class.h"
#include "motion_path_class.h"
#include "sketch_matcher_class.h"
#include "time_map_class.h"
#include "track_keys_class.h"

namespace dragimation {

void register_classes() {
	gdx::register_class<MotionPathClass>("DragimationMotionPath");
	gdx::register_class<DragProjectorClass>("DragimationDragProjector");
	gdx::register_class<TimeMapClass>("DragimationTimeMap");
	gdx::register_class<SketchMatcherClass>("DragimationSketchMatcher");
	gdx::register_class<TrackKeysClass>("DragimationTrackKeys");
}

} // namespace dragimation
