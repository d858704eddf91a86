# main job
