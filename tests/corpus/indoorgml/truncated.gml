<?xml version="1.0"?>
<IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns="http://www.opengis.net/indoorgml/1.0/core">
<multiLayeredGraph><MultiLayeredGraph gml:id="MG"><spaceLayers><spaceLayerMember><SpaceLayer gml:id="L">
<nodes gml:id="N">
<