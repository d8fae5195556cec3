camera: {model: rectified_stereo, width: 64, height: 32, fx: 40.5, fy: 40.5, cx: 31.5, cy: 15.5, bf: 8.1}
