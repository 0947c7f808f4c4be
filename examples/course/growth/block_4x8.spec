# Chapter 4 of docs/course: a block of 4 strips of 8 photos at 1:5000
# (tie points on a grid, control at the corners), to see how the cost of
# the factorisation grows with the number of photos.
title = Block of 4 strips of 8 photos
seed = 1
frame = local
flight = 765, 4, 8, 0
