\ family: core.band_choice
\ equations: (2.21)
\ mission: survey
\ components: band_choice
\ rows: 5
core.band_choice[UAV-1,0]: 0 == 0
core.band_choice[UAV-1,1]: -1 core.b[UAV-1,1] +1 core.s[UAV-1,band-1,cruise,1] +1 core.s[UAV-1,band-1,loiter,1] +1 core.s[UAV-1,band-1,military,1] +1 core.s[UAV-1,band-2,cruise,1] +1 core.s[UAV-1,band-2,loiter,1] +1 core.s[UAV-1,band-2,military,1] +1 core.s[UAV-1,band-3,cruise,1] +1 core.s[UAV-1,band-3,loiter,1] +1 core.s[UAV-1,band-3,military,1] +1 core.s[UAV-1,band-4,cruise,1] +1 core.s[UAV-1,band-4,loiter,1] +1 core.s[UAV-1,band-4,military,1] == 0
core.band_choice[UAV-1,2]: -1 core.b[UAV-1,2] +1 core.s[UAV-1,band-1,cruise,2] +1 core.s[UAV-1,band-1,loiter,2] +1 core.s[UAV-1,band-1,military,2] +1 core.s[UAV-1,band-2,cruise,2] +1 core.s[UAV-1,band-2,loiter,2] +1 core.s[UAV-1,band-2,military,2] +1 core.s[UAV-1,band-3,cruise,2] +1 core.s[UAV-1,band-3,loiter,2] +1 core.s[UAV-1,band-3,military,2] +1 core.s[UAV-1,band-4,cruise,2] +1 core.s[UAV-1,band-4,loiter,2] +1 core.s[UAV-1,band-4,military,2] == 0
core.band_choice[UAV-1,3]: -1 core.b[UAV-1,3] +1 core.s[UAV-1,band-1,cruise,3] +1 core.s[UAV-1,band-1,loiter,3] +1 core.s[UAV-1,band-1,military,3] +1 core.s[UAV-1,band-2,cruise,3] +1 core.s[UAV-1,band-2,loiter,3] +1 core.s[UAV-1,band-2,military,3] +1 core.s[UAV-1,band-3,cruise,3] +1 core.s[UAV-1,band-3,loiter,3] +1 core.s[UAV-1,band-3,military,3] +1 core.s[UAV-1,band-4,cruise,3] +1 core.s[UAV-1,band-4,loiter,3] +1 core.s[UAV-1,band-4,military,3] == 0
core.band_choice[UAV-1,4]: 0 == 0
