# module segmentation: sources added as the module lands
