<?xml version="1.0"?>
<IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns="http://www.opengis.net/indoorgml/1.0/core">
<multiLayeredGraph><MultiLayeredGraph gml:id="MG"><spaceLayers><spaceLayerMember><SpaceLayer gml:id="L">
<nodes gml:id="N">
<stateMember><State gml:id="A"><geometry><gml:Point><gml:pos>0 0 0</gml:pos></gml:Point></geometry></State></stateMember>
<stateMember><State gml:id="B"><geometry><gml:Point><gml:pos>20 0 0</gml:pos></gml:Point></geometry></State></stateMember>
</nodes>
<edges gml:id="E"><transitionMember><Transition gml:id="AB"><connects xlink:href="#A"/><connects xlink:href="#Z"/></Transition></transitionMember></edges>
</SpaceLayer></spaceLayerMember></spaceLayers></MultiLayeredGraph></multiLayeredGraph>
</IndoorFeatures>
