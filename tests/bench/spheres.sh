#!/usr/bin/env bash
# spheres.sh N [SEED]: a scene of N random spheres over a floor, two lights, for benchmarks.
set -eu
N=${1:?usage: spheres.sh N [SEED]}
SEED=${2:-1}
awk -v n="$N" -v seed="$SEED" 'BEGIN {
    srand(seed);
    print "{";
    print "  \"camera\": {\"eye\": [0, 6, 22], \"towards\": [0, -0.3, -1], \"up\": [0, 1, 0], \"half_angle\": 32},";
    print "  \"image\": {\"width\": 640, \"height\": 480},";
    print "  \"background\": [0.02, 0.03, 0.06], \"ambient\": [0.1, 0.1, 0.1],";
    print "  \"lights\": [{\"type\": \"point\", \"position\": [-10, 20, 15], \"color\": [0.8, 0.8, 0.8]},";
    print "             {\"type\": \"directional\", \"direction\": [0.5, -1, -0.3], \"color\": [0.3, 0.3, 0.35]}],";
    print "  \"materials\": {\"a\": {\"diffuse\": [0.8, 0.3, 0.2], \"specular\": [0.4, 0.4, 0.4], \"shininess\": 40},";
    print "                \"b\": {\"diffuse\": [0.2, 0.4, 0.8], \"specular\": [0.4, 0.4, 0.4], \"shininess\": 40}},";
    print "  \"objects\": [";
    print "    {\"type\": \"plane\", \"normal\": [0, 1, 0], \"d\": 1},";
    side = sqrt(n) * 1.2;
    for (k = 0; k < n; k++) {
        printf "    {\"type\": \"sphere\", \"center\": [%.4f, %.4f, %.4f], \"radius\": %.4f, \"material\": \"%s\"}%s\n",
            (rand() - 0.5) * side, rand() * 4 - 0.5, (rand() - 0.5) * side - 4, 0.2 + rand() * 0.5,
            (k % 2) ? "a" : "b", (k + 1 < n) ? "," : "";
    }
    print "  ]";
    print "}";
}'
