<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000201" rootId="1000333" dataRevision="ba49a727-a859-4693-be16-d98af78432f1">
 <object type="GraphWorld" name="world" id="1000334">
  <section class="NavigationWorld">
   <double name="trainingNoise">0</double>
   <double name="evaluationNoise">0</double>
   <int name="positionCount">36</int>
   <int name="actionCount">4</int>
  </section>
  <section class="GraphWorld">
   <int name="positions">36</int>
   <int name="actionsPerPosition">4</int>
   <double name="selfEdgeFraction">0.4</double>
   <int name="diameter">16</int>
   <int64 name="seed">1</int64>
  </section>
 </object>
 <object type="HnnExperiment" name="hnn-random" id="1000335">
  <section class="HnnExperiment">
   <reference name="world" id="1000334"/>
   <string name="experimentType">hnn-random</string>
   <string name="description">Fig. 4.8: 1000 random undirected graphs (36 positions, degree 4, 40 % self-edges, diameter 16), an HNN with 36, 18 and 6 states per level trained for 70,000 steps each</string>
   <int name="worlds">1000</int>
   <ints name="levels">36 18 6</ints>
   <int64 name="trainingSteps">70000</int64>
   <int64 name="evaluationInterval">2000</int64>
   <int64 name="phaseTwoStart">35000</int64>
   <double name="destinationWeight">0.9</double>
   <double name="actionInstructorRate">0.05</double>
   <double name="messageCutoff">0.001</double>
   <int name="randomActions">3</int>
   <int name="stepsPerGoal">72</int>
   <int64 name="seed">1</int64>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
