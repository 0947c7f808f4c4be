# Chapter 4 of docs/course: a block of 8 strips of 16 photos at 1:5000
# (tie points on a grid, control at the corners), to see how the cost of
# the factorisation grows with the number of photos.
title = Block of 8 strips of 16 photos
seed = 1
frame = local
flight = 765, 8, 16, 0
