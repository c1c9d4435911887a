\ family: operating_range.range_limit
\ equations: (2.3)
\ mission: core
\ components: range_limit
\ rows: 45
operating_range.range_limit[UAV-1,2,1]: +0.987688341 core.x[UAV-1,2] +0.156434465 core.y[UAV-1,2] <= 36.3641614
operating_range.range_limit[UAV-1,2,2]: +0.951056516 core.x[UAV-1,2] +0.309016994 core.y[UAV-1,2] <= 37.5236685
operating_range.range_limit[UAV-1,2,3]: +0.891006524 core.x[UAV-1,2] +0.4539905 core.y[UAV-1,2] <= 38.3729036
operating_range.range_limit[UAV-1,2,4]: +0.809016994 core.x[UAV-1,2] +0.587785252 core.y[UAV-1,2] <= 38.8909558
operating_range.range_limit[UAV-1,2,5]: +0.707106781 core.x[UAV-1,2] +0.707106781 core.y[UAV-1,2] <= 39.065069
operating_range.range_limit[UAV-1,2,6]: +0.587785252 core.x[UAV-1,2] +0.809016994 core.y[UAV-1,2] <= 38.8909558
operating_range.range_limit[UAV-1,2,7]: +0.4539905 core.x[UAV-1,2] +0.891006524 core.y[UAV-1,2] <= 38.3729036
operating_range.range_limit[UAV-1,2,8]: +0.309016994 core.x[UAV-1,2] +0.951056516 core.y[UAV-1,2] <= 37.5236685
operating_range.range_limit[UAV-1,2,9]: +0.156434465 core.x[UAV-1,2] +0.987688341 core.y[UAV-1,2] <= 36.3641614
operating_range.range_limit[UAV-1,2,12]: -0.309016994 core.x[UAV-1,2] +0.951056516 core.y[UAV-1,2] <= 31.3433286
operating_range.range_limit[UAV-1,2,13]: -0.4539905 core.x[UAV-1,2] +0.891006524 core.y[UAV-1,2] <= 29.2930936
operating_range.range_limit[UAV-1,2,37]: +0.891006524 core.x[UAV-1,2] -0.4539905 core.y[UAV-1,2] <= 29.2930936
operating_range.range_limit[UAV-1,2,38]: +0.951056516 core.x[UAV-1,2] -0.309016994 core.y[UAV-1,2] <= 31.3433286
operating_range.range_limit[UAV-1,3,0]: +1 core.x[UAV-1,3] <= 34.9229333
operating_range.range_limit[UAV-1,3,1]: +0.987688341 core.x[UAV-1,3] +0.156434465 core.y[UAV-1,3] <= 36.3641614
operating_range.range_limit[UAV-1,3,2]: +0.951056516 core.x[UAV-1,3] +0.309016994 core.y[UAV-1,3] <= 37.5236685
operating_range.range_limit[UAV-1,3,3]: +0.891006524 core.x[UAV-1,3] +0.4539905 core.y[UAV-1,3] <= 38.3729036
operating_range.range_limit[UAV-1,3,4]: +0.809016994 core.x[UAV-1,3] +0.587785252 core.y[UAV-1,3] <= 38.8909558
operating_range.range_limit[UAV-1,3,5]: +0.707106781 core.x[UAV-1,3] +0.707106781 core.y[UAV-1,3] <= 39.065069
operating_range.range_limit[UAV-1,3,6]: +0.587785252 core.x[UAV-1,3] +0.809016994 core.y[UAV-1,3] <= 38.8909558
operating_range.range_limit[UAV-1,3,7]: +0.4539905 core.x[UAV-1,3] +0.891006524 core.y[UAV-1,3] <= 38.3729036
operating_range.range_limit[UAV-1,3,8]: +0.309016994 core.x[UAV-1,3] +0.951056516 core.y[UAV-1,3] <= 37.5236685
operating_range.range_limit[UAV-1,3,9]: +0.156434465 core.x[UAV-1,3] +0.987688341 core.y[UAV-1,3] <= 36.3641614
operating_range.range_limit[UAV-1,3,10]: +1 core.y[UAV-1,3] <= 34.9229333
operating_range.range_limit[UAV-1,3,11]: -0.156434465 core.x[UAV-1,3] +0.987688341 core.y[UAV-1,3] <= 33.2354721
operating_range.range_limit[UAV-1,3,12]: -0.309016994 core.x[UAV-1,3] +0.951056516 core.y[UAV-1,3] <= 31.3433286
operating_range.range_limit[UAV-1,3,13]: -0.4539905 core.x[UAV-1,3] +0.891006524 core.y[UAV-1,3] <= 29.2930936
operating_range.range_limit[UAV-1,3,14]: -0.587785252 core.x[UAV-1,3] +0.809016994 core.y[UAV-1,3] <= 27.1352508
operating_range.range_limit[UAV-1,3,36]: +0.809016994 core.x[UAV-1,3] -0.587785252 core.y[UAV-1,3] <= 27.1352508
operating_range.range_limit[UAV-1,3,37]: +0.891006524 core.x[UAV-1,3] -0.4539905 core.y[UAV-1,3] <= 29.2930936
operating_range.range_limit[UAV-1,3,38]: +0.951056516 core.x[UAV-1,3] -0.309016994 core.y[UAV-1,3] <= 31.3433286
operating_range.range_limit[UAV-1,3,39]: +0.987688341 core.x[UAV-1,3] -0.156434465 core.y[UAV-1,3] <= 33.2354721
operating_range.range_limit[UAV-1,4,1]: +0.987688341 core.x[UAV-1,4] +0.156434465 core.y[UAV-1,4] <= 36.3641614
operating_range.range_limit[UAV-1,4,2]: +0.951056516 core.x[UAV-1,4] +0.309016994 core.y[UAV-1,4] <= 37.5236685
operating_range.range_limit[UAV-1,4,3]: +0.891006524 core.x[UAV-1,4] +0.4539905 core.y[UAV-1,4] <= 38.3729036
operating_range.range_limit[UAV-1,4,4]: +0.809016994 core.x[UAV-1,4] +0.587785252 core.y[UAV-1,4] <= 38.8909558
operating_range.range_limit[UAV-1,4,5]: +0.707106781 core.x[UAV-1,4] +0.707106781 core.y[UAV-1,4] <= 39.065069
operating_range.range_limit[UAV-1,4,6]: +0.587785252 core.x[UAV-1,4] +0.809016994 core.y[UAV-1,4] <= 38.8909558
operating_range.range_limit[UAV-1,4,7]: +0.4539905 core.x[UAV-1,4] +0.891006524 core.y[UAV-1,4] <= 38.3729036
operating_range.range_limit[UAV-1,4,8]: +0.309016994 core.x[UAV-1,4] +0.951056516 core.y[UAV-1,4] <= 37.5236685
operating_range.range_limit[UAV-1,4,9]: +0.156434465 core.x[UAV-1,4] +0.987688341 core.y[UAV-1,4] <= 36.3641614
operating_range.range_limit[UAV-1,4,12]: -0.309016994 core.x[UAV-1,4] +0.951056516 core.y[UAV-1,4] <= 31.3433286
operating_range.range_limit[UAV-1,4,13]: -0.4539905 core.x[UAV-1,4] +0.891006524 core.y[UAV-1,4] <= 29.2930936
operating_range.range_limit[UAV-1,4,37]: +0.891006524 core.x[UAV-1,4] -0.4539905 core.y[UAV-1,4] <= 29.2930936
operating_range.range_limit[UAV-1,4,38]: +0.951056516 core.x[UAV-1,4] -0.309016994 core.y[UAV-1,4] <= 31.3433286
